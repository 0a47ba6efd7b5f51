//! The words that name the crate's enum values, shared by the file, the command line and the
//! API: each enum lists its words once ([`Named::NAMES`]), reads them with `FromStr` and writes
//! them with `Display`.
//!
//! A word is lower-case ASCII, as the `toonbend/1` file spells it where the file has the field
//! (`"smoothing": "paper"`, `"motion_space": "root"`). A mode with a parameter takes it after a
//! colon (`gaussian:2.5`, see [`Smoothing`](crate::Smoothing)).

use crate::bend::Curve;

/// An enum whose values are named by words.
///
/// `value.to_string().parse()` gives `value` back for every value that has a word.
pub trait Named: std::str::FromStr<Err = WordError> + std::fmt::Display {
    /// What a value of the enum is, in messages: `"smoothing"`, `"motion space"`.
    const WHAT: &'static str;
    /// The words, in declaration order. A mode that takes a parameter is listed by its bare
    /// word.
    const NAMES: &'static [&'static str];
}

/// Why a word was refused.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum WordError {
    /// No value has this word.
    #[error("unknown {what} \"{found}\"; possible values: {}", expected.join(", "))]
    Unknown {
        /// What was named (`"smoothing"`).
        what: &'static str,
        /// The word given.
        found: String,
        /// The words there are.
        expected: &'static [&'static str],
    },
    /// The word is known, but not with the parameter given.
    #[error("{what} \"{found}\": {reason}")]
    BadParameter {
        /// What was named.
        what: &'static str,
        /// The whole word given, parameter included.
        found: String,
        /// What the parameter must be.
        reason: &'static str,
    },
}

impl WordError {
    /// `found` names no value of `T`.
    #[must_use]
    pub fn unknown<T: Named>(found: &str) -> WordError {
        WordError::Unknown {
            what: T::WHAT,
            found: found.to_string(),
            expected: T::NAMES,
        }
    }

    /// `found` names a value of `T` with a parameter it cannot take.
    #[must_use]
    pub fn bad_parameter<T: Named>(found: &str, reason: &'static str) -> WordError {
        WordError::BadParameter {
            what: T::WHAT,
            found: found.to_string(),
            reason,
        }
    }
}

/// Gives a plain enum its words: [`Named`], `FromStr` and `Display`, from one list of
/// `Variant => "word"`. Variants that have no word (data that cannot be spelt, like a curve
/// table) are listed after `unnamed:` with the word `Display` writes for them, which does not
/// parse.
macro_rules! words {
    ($ty:ident, $what:literal, { $($variant:ident => $word:literal),+ $(,)? }
        $(, unnamed: $unnamed:pat => $shown:literal)?) => {
        impl $crate::words::Named for $ty {
            const WHAT: &'static str = $what;
            const NAMES: &'static [&'static str] = &[$($word),+];
        }

        impl ::std::str::FromStr for $ty {
            type Err = $crate::words::WordError;

            fn from_str(word: &str) -> ::std::result::Result<Self, Self::Err> {
                match word {
                    $($word => Ok($ty::$variant),)+
                    _ => Err($crate::words::WordError::unknown::<$ty>(word)),
                }
            }
        }

        impl ::std::fmt::Display for $ty {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str(match self {
                    $($ty::$variant => $word,)+
                    $($unnamed => $shown,)?
                })
            }
        }
    };
}
pub(crate) use words;

// The curve's words are here rather than beside it: `bend.rs` depends on glam alone. A table
// has no word (it is data: `CurveTable::new`, or `table:FILE` on the command line).
words!(Curve, "curve", { Paper => "paper", Sin2 => "sin2", Smoothstep => "smoothstep" },
    unnamed: Curve::Table(_) => "table");

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bend::CurveTable;

    #[test]
    fn curve_words_read_back_and_a_table_has_none() {
        for &word in Curve::NAMES {
            let curve: Curve = word.parse().unwrap();
            assert_eq!(curve.to_string(), word);
        }
        let table = Curve::Table(CurveTable::new(&[0.0, 1.0]).unwrap());
        assert_eq!(table.to_string(), "table");
        let err = "table".parse::<Curve>().unwrap_err();
        assert_eq!(
            err.to_string(),
            "unknown curve \"table\"; possible values: paper, sin2, smoothstep"
        );
    }

    #[test]
    fn words_are_case_sensitive_as_the_file_is() {
        assert!("Paper".parse::<Curve>().is_err());
    }
}
