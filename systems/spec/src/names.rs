//! "Did you mean": the closest of the names a user could have meant, for
//! the messages about a name that is not there (a variable, a parameter
//! set, a variant, an experiment). By the Damerau–Levenshtein distance of
//! the `strsim` crate (clap's), ignoring case: at most a third of the name's length
//! (and at least one edit), so that `betae` finds `beta_e` and `xyz` finds
//! nothing.

/// The candidate closest to `name`, if one is close enough.
pub fn closest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let wanted = name.to_lowercase();
    let limit = (wanted.chars().count() / 3).max(1);
    candidates
        .into_iter()
        .map(|c| (strsim::damerau_levenshtein(&wanted, &c.to_lowercase()), c))
        .filter(|&(d, c)| d <= limit && c != name)
        .min_by_key(|&(d, _)| d)
        .map(|(_, c)| c)
}

/// `; did you mean `x`?` for a message, or nothing.
pub fn suggestion<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    closest(name, candidates).map_or(String::new(), |c| format!("; did you mean `{c}`?"))
}

/// Whether `text` contains `name` as a word: not inside a longer name
/// (`M-CAL` is in "the M-CAL set", not in "M-CAL2" or "XM-CAL").
pub fn names_word(text: &str, name: &str) -> bool {
    let word = |c: char| c.is_alphanumeric() || c == '-' || c == '_';
    text.match_indices(name).any(|(at, _)| {
        let before = text[..at].chars().next_back().is_some_and(word);
        let after = text[at + name.len()..].chars().next().is_some_and(word);
        !before && !after
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn near_names_are_suggested_and_far_ones_not() {
        let names = ["beta_e", "p_s", "theta_start", "m_load"];
        assert_eq!(closest("betae", names), Some("beta_e"));
        assert_eq!(closest("Theta_Start", names), Some("theta_start"));
        assert_eq!(closest("mload", names), Some("m_load"));
        assert_eq!(closest("xyz", names), None);
        assert_eq!(closest("beta_e", names), None, "the name itself is not a suggestion");
        assert_eq!(suggestion("p_x", names), "; did you mean `p_s`?");
        assert_eq!(suggestion("unknown_thing", names), "");
    }
}
