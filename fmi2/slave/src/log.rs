//! Log categories and message formatting. Messages are formatted into a
//! buffer allocated once per instance, so logging never allocates; the
//! C call to the master's logger happens in `abi`.

use std::ffi::CStr;
use std::fmt::{self, Write};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    StatusWarning,
    StatusDiscard,
    StatusError,
    StatusFatal,
    Calls,
}

impl Category {
    pub const ALL: [Category; 5] =
        [Category::StatusWarning, Category::StatusDiscard, Category::StatusError, Category::StatusFatal, Category::Calls];

    pub const fn name(self) -> &'static CStr {
        match self {
            Category::StatusWarning => c"logStatusWarning",
            Category::StatusDiscard => c"logStatusDiscard",
            Category::StatusError => c"logStatusError",
            Category::StatusFatal => c"logStatusFatal",
            Category::Calls => c"logCalls",
        }
    }

    pub const fn description(self) -> &'static str {
        match self {
            Category::StatusWarning => "Functions that return fmi2Warning (always logged)",
            Category::StatusDiscard => "Functions that return fmi2Discard (always logged)",
            Category::StatusError => "Functions that return fmi2Error (always logged)",
            Category::StatusFatal => "Functions that return fmi2Fatal (always logged)",
            Category::Calls => "Every call of an FMI function, with its arguments",
        }
    }

    const fn bit(self) -> u8 {
        1 << self as u8
    }

    /// Every status other than fmi2OK reaches the master even with debug
    /// logging off: FMI 2.0 §2.1.5 makes the logger the channel for "a
    /// function that does not behave as desired", and debug logging
    /// (fmi2SetDebugLogging) switches the information messages (here the
    /// calls). A master must be able to say why it got a warning (a held
    /// measurement, values not yet computed) as much as why a step failed.
    const fn always(self) -> bool {
        !matches!(self, Category::Calls)
    }
}

/// The meta category that switches all others.
pub const LOG_ALL: &str = "logAll";
pub const LOG_ALL_DESCRIPTION: &str = "All categories above";

/// The category names in the order of LogCategories in modelDescription.xml.
pub fn category_names() -> impl Iterator<Item = (&'static str, &'static str)> {
    Category::ALL
        .iter()
        .map(|c| (c.name().to_str().expect("ASCII"), c.description()))
        .chain(std::iter::once((LOG_ALL, LOG_ALL_DESCRIPTION)))
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Enabled(u8);

impl Enabled {
    pub fn all(on: bool) -> Enabled {
        Enabled(if on { Category::ALL.iter().fold(0, |m, c| m | c.bit()) } else { 0 })
    }
    pub fn logs(self, c: Category) -> bool {
        c.always() || self.0 & c.bit() != 0
    }
    /// Sets the named categories; an unknown name changes nothing and is
    /// returned as the error.
    pub fn set<'a>(&mut self, on: bool, names: impl Iterator<Item = &'a str> + Clone) -> Result<(), &'a str> {
        let mut mask = 0u8;
        for n in names {
            if n == LOG_ALL {
                mask |= Enabled::all(true).0;
            } else {
                match Category::ALL.iter().find(|c| c.name().to_bytes() == n.as_bytes()) {
                    Some(c) => mask |= c.bit(),
                    None => return Err(n),
                }
            }
        }
        if on {
            self.0 |= mask;
        } else {
            self.0 &= !mask;
        }
        Ok(())
    }
}

/// A fixed-capacity, NUL-terminated message buffer.
pub struct MessageBuffer {
    buf: Vec<u8>,
}

pub const MESSAGE_CAPACITY: usize = 1024;

impl MessageBuffer {
    pub fn new() -> MessageBuffer {
        MessageBuffer { buf: Vec::with_capacity(MESSAGE_CAPACITY) }
    }

    /// Formats `args` (truncated to the capacity, interior NULs replaced) and
    /// returns it as a C string.
    pub fn format(&mut self, args: fmt::Arguments<'_>) -> &CStr {
        self.buf.clear();
        let _ = self.write_fmt(args);
        self.buf.push(0);
        CStr::from_bytes_with_nul(&self.buf).expect("one trailing NUL, no interior NUL")
    }
}

impl Default for MessageBuffer {
    fn default() -> Self {
        Self::new()
    }
}

impl Write for MessageBuffer {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        for &b in s.as_bytes() {
            if self.buf.len() + 1 >= MESSAGE_CAPACITY {
                return Err(fmt::Error);
            }
            self.buf.push(if b == 0 { b'?' } else { b });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn categories_switch_and_every_status_but_ok_always_logs() {
        let mut e = Enabled::all(false);
        assert!(e.logs(Category::StatusError));
        assert!(e.logs(Category::StatusWarning));
        assert!(!e.logs(Category::Calls));
        e.set(true, ["logCalls"].into_iter()).unwrap();
        assert!(e.logs(Category::Calls));
        assert_eq!(e.set(true, ["logCalls", "nope"].into_iter()), Err("nope"));
        e.set(false, ["logAll"].into_iter()).unwrap();
        assert!(!e.logs(Category::Calls));
        assert!(e.logs(Category::StatusFatal));
    }

    #[test]
    fn message_truncates_without_growing() {
        let mut m = MessageBuffer::new();
        let long = "x".repeat(5000);
        let c = m.format(format_args!("{long}\0tail"));
        assert_eq!(c.to_bytes().len(), MESSAGE_CAPACITY - 1);
        assert_eq!(m.buf.capacity(), MESSAGE_CAPACITY);
    }
}
