//! A clap parser for the words of the library's enums, so a flag reads the same words as the
//! rig file and the bindings.

use toonbend::words::Named;

/// A clap parser for the words of a model enum: clap lists [`Named::NAMES`] in help and
/// completions, and `FromStr` reads the value (so a word's parameter, as in `gaussian:2`,
/// gets through, and the model's message says what is wrong).
pub fn words<T>() -> WordParser<T> {
    WordParser(std::marker::PhantomData)
}

/// What [`words`] gives.
pub struct WordParser<T>(std::marker::PhantomData<fn() -> T>);

impl<T> Clone for WordParser<T> {
    fn clone(&self) -> Self {
        WordParser(std::marker::PhantomData)
    }
}

impl<T: Named + Clone + Send + Sync + 'static> clap::builder::TypedValueParser for WordParser<T> {
    type Value = T;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        arg: Option<&clap::Arg>,
        value: &std::ffi::OsStr,
    ) -> Result<T, clap::Error> {
        clap::builder::StringValueParser::new()
            .try_map(|s| s.parse::<T>())
            .parse_ref(cmd, arg, value)
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = clap::builder::PossibleValue> + '_>> {
        Some(Box::new(T::NAMES.iter().map(clap::builder::PossibleValue::new)))
    }
}
