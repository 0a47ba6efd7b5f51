//! The enums' words: the same in the rig file, on the command line and in the API, each read
//! back as the value it names.

use toonbend::words::{Named, WordError};
use toonbend::{Curve, MotionSpace, Rig, Smoothing};

/// Every word of `T` reads as a value that writes the same word, and a word that is not one
/// is refused with the list.
fn words_read_back<T: Named + std::fmt::Debug>() {
    for &word in T::NAMES {
        let value: T = word.parse().unwrap_or_else(|e| panic!("{word}: {e}"));
        assert_eq!(value.to_string(), word, "{value:?}");
    }
    match "no-such-word".parse::<T>() {
        Err(WordError::Unknown { what, expected, .. }) => {
            assert_eq!((what, expected), (T::WHAT, T::NAMES));
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn every_enum_reads_its_words_back() {
    words_read_back::<Smoothing>();
    words_read_back::<MotionSpace>();
    words_read_back::<Curve>();
    words_read_back::<toonbend::bvh::Plane>();
    #[cfg(feature = "render")]
    words_read_back::<toonbend::render::Framing>();
}

fn rig_with_bend(field: &str, word: &str) -> Rig {
    Rig::from_json(&format!(
        r#"{{"format": "toonbend/1", "fps": 24, "bend": {{"{field}": "{word}"}},
            "bones": [{{"name": "hip", "length": 1}}]}}"#
    ))
    .unwrap_or_else(|e| panic!("{field} = {word}: {e}"))
}

#[test]
fn the_file_says_what_the_words_say() {
    for &word in Smoothing::NAMES {
        let rig = rig_with_bend("smoothing", word);
        assert_eq!(rig.global_bend().smoothing, word.parse().unwrap(), "{word}");
    }
    for &word in MotionSpace::NAMES {
        let rig = rig_with_bend("motion_space", word);
        assert_eq!(rig.global_bend().motion_space, word.parse().unwrap(), "{word}");
    }
}

#[cfg(feature = "schema")]
#[test]
fn the_schema_lists_the_words() {
    let schema: serde_json::Value = serde_json::from_str(&toonbend::format::json_schema()).unwrap();
    let listed = |name: &str| -> Vec<String> {
        schema["$defs"][name]["oneOf"]
            .as_array()
            .unwrap_or_else(|| panic!("{name} in the schema"))
            .iter()
            .map(|v| v["const"].as_str().unwrap().to_string())
            .collect()
    };
    assert_eq!(listed("SmoothingFile"), Smoothing::NAMES);
    assert_eq!(listed("MotionSpaceFile"), MotionSpace::NAMES);
}

#[cfg(feature = "cli")]
mod cli {
    use toonbend::words::Named;
    use toonbend::{MotionSpace, Smoothing};

    use crate::support::toonbend;

    fn summary(smoothing: &str) -> String {
        let out = toonbend(&[
            "inspect",
            "builtin:walker",
            "--clip",
            "walk",
            "--summary",
            "--format",
            "csv",
            "--smoothing",
            smoothing,
        ]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8(out.stdout).unwrap()
    }

    #[test]
    fn a_smoothing_parameter_reaches_the_solve() {
        assert_eq!(summary("gaussian:1.5"), summary("gaussian"));
        assert_ne!(summary("gaussian:4"), summary("gaussian"));
        assert_eq!(summary("spring:0.04"), summary("spring"));
        assert_ne!(summary("spring:0.2"), summary("spring"));
    }

    #[test]
    fn help_lists_the_words() {
        let out = toonbend(&["render", "--help"]);
        let help = String::from_utf8(out.stdout).unwrap();
        for names in [
            Smoothing::NAMES,
            MotionSpace::NAMES,
            toonbend::render::Framing::NAMES,
        ] {
            let list = format!("[possible values: {}]", names.join(", "));
            assert!(help.contains(&list), "{list} not in\n{help}");
        }
        for word in ["gaussian:SIGMA", "spring:HALF_LIFE_S", "table:FILE"] {
            assert!(help.contains(word), "{word} not in\n{help}");
        }
        let out = toonbend(&["import-bvh", "--help"]);
        let help = String::from_utf8(out.stdout).unwrap();
        let list = format!("[possible values: {}]", toonbend::bvh::Plane::NAMES.join(", "));
        assert!(help.contains(&list), "{list} not in\n{help}");
    }
}
