//! The alternatives of a selector: a parameter whose value picks one law,
//! valve or integrator from a short list. The FMI layer declares it as an
//! Enumeration type with these items, the command line accepts the item
//! names, and the reports print the labels.

/// One alternative: the code the model reads, the name tools and the
/// command line use (lower case, `snake_case`), and the label the reports
/// and the documentation print.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Choice {
    pub value: i32,
    pub name: &'static str,
    pub label: &'static str,
}

/// The alternatives of one selector, under a type name (FMI's
/// `SimpleType`, which must not be the name of any variable).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Choices {
    pub type_name: &'static str,
    pub description: &'static str,
    pub items: &'static [Choice],
}

impl Choices {
    pub fn by_value(&self, value: i32) -> Option<&Choice> {
        self.items.iter().find(|c| c.value == value)
    }

    pub fn by_name(&self, name: &str) -> Option<&Choice> {
        self.items.iter().find(|c| c.name == name)
    }

    /// The smallest and largest code (the FMI min and max).
    pub const fn bounds(&self) -> (i32, i32) {
        let (mut lo, mut hi) = (i32::MAX, i32::MIN);
        let mut i = 0;
        while i < self.items.len() {
            let v = self.items[i].value;
            if v < lo {
                lo = v;
            }
            if v > hi {
                hi = v;
            }
            i += 1;
        }
        (lo, hi)
    }

    /// "1 (pi), 2 (pi_ff) or 3 (cascade)", for messages.
    pub fn listing(&self) -> String {
        let each: Vec<String> = self.items.iter().map(|c| format!("{} ({})", c.value, c.name)).collect();
        match each.split_last() {
            Some((last, [])) => last.clone(),
            Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
            None => String::new(),
        }
    }

    /// Why the list cannot be an FMI Enumeration, if it cannot: empty,
    /// a code or a name twice, or a name that is not a plain identifier.
    pub fn defect(&self) -> Option<String> {
        let t = self.type_name;
        if self.items.is_empty() {
            return Some(format!("type `{t}` has no items"));
        }
        for (i, c) in self.items.iter().enumerate() {
            let rest = &self.items[..i];
            if rest.iter().any(|d| d.value == c.value) {
                return Some(format!("type `{t}`: code {} appears twice", c.value));
            }
            if rest.iter().any(|d| d.name == c.name) {
                return Some(format!("type `{t}`: item `{}` appears twice", c.name));
            }
            let plain = c.name.chars().next().is_some_and(|x| x.is_ascii_lowercase())
                && c.name.chars().all(|x| x.is_ascii_lowercase() || x.is_ascii_digit() || x == '_');
            if !plain || c.label.is_empty() {
                return Some(format!("type `{t}`: item `{}` needs a snake_case name and a label", c.name));
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const LAWS: Choices = Choices {
        type_name: "Law",
        description: "A law",
        items: &[
            Choice { value: 1, name: "pi", label: "PI" },
            Choice { value: 2, name: "pi_ff", label: "PI + FF" },
            Choice { value: -1, name: "mirror", label: "mirrored" },
        ],
    };

    #[test]
    fn looks_up_lists_and_bounds() {
        assert_eq!(LAWS.by_name("pi_ff").map(|c| c.value), Some(2));
        assert_eq!(LAWS.by_value(-1).map(|c| c.name), Some("mirror"));
        assert!(LAWS.by_value(0).is_none() && LAWS.by_name("PI").is_none());
        assert_eq!(LAWS.bounds(), (-1, 2));
        assert_eq!(LAWS.listing(), "1 (pi), 2 (pi_ff) or -1 (mirror)");
        assert_eq!(LAWS.defect(), None);
    }

    #[test]
    fn a_selector_parameter_takes_only_its_codes() {
        let m = crate::Meta::choice("mode", &LAWS);
        assert_eq!((m.min, m.max, m.kind), (-1.0, 2.0, crate::Kind::Integer));
        assert_eq!(m.violation(2.0), None);
        assert_eq!(m.violation(0.0).as_deref(), Some("must be 1 (pi), 2 (pi_ff) or -1 (mirror)"));
        assert_eq!(m.violation(3.0).as_deref(), Some("must be <= 2"));
    }

    #[test]
    fn finds_defects() {
        let twice = Choices { items: &[Choice { value: 1, name: "a", label: "A" }, Choice { value: 1, name: "b", label: "B" }], ..LAWS };
        assert_eq!(twice.defect().as_deref(), Some("type `Law`: code 1 appears twice"));
        let upper = Choices { items: &[Choice { value: 1, name: "PI", label: "PI" }], ..LAWS };
        assert!(upper.defect().is_some_and(|d| d.contains("snake_case")));
        assert!(Choices { items: &[], ..LAWS }.defect().is_some());
    }
}
