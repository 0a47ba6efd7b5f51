//! "Save to rig": the settings the rig file can hold written into its `bend` object, the rest
//! of the file kept byte for byte; a backup first; both written whole (a temporary file
//! renamed into place), so that a kill at any moment leaves the old file or the new one.

use std::path::{Path, PathBuf};

use serde_json::{Map, Value};

use toonbend::Rig;

use super::super::common::rig_from_bytes;
use super::super::input;
use super::super::output::write_file;

/// Why a save did not happen, and the HTTP status that says so.
#[derive(Debug)]
pub enum Refused {
    /// 409: the file is not what the page was looking at.
    Conflict(String),
    /// 400: the new file would not load.
    Bad(String),
    /// 500: the disk said no.
    Failed(String),
}

/// Where the backup of `rig` goes: `RIG.bak` beside it.
pub fn backup_path(rig: &Path) -> PathBuf {
    let mut name = rig.file_name().unwrap_or_default().to_os_string();
    name.push(".bak");
    rig.with_file_name(name)
}

/// `text` with `fields` set in its top-level `bend` object (added if absent); every other
/// byte as it was.
pub fn with_bend_fields(text: &str, fields: &Map<String, Value>) -> Result<String, String> {
    let doc: Value = serde_json::from_str(text).map_err(|e| format!("the rig is not JSON: {e}"))?;
    let Value::Object(top) = &doc else {
        return Err("the rig is not a JSON object".into());
    };
    let mut bend = match top.get("bend") {
        Some(Value::Object(b)) => b.clone(),
        Some(_) => return Err("the rig's \"bend\" is not an object".into()),
        None => Map::new(),
    };
    for (k, v) in fields {
        bend.insert(k.clone(), v.clone());
    }
    let new_bend = serde_json::to_string(&Value::Object(bend)).expect("JSON values serialize");
    Ok(match top_level_value_span(text, "bend") {
        Some((start, end)) => format!("{}{new_bend}{}", &text[..start], &text[end..]),
        None => {
            let open = text.find('{').expect("a JSON object starts with {");
            let rest = &text[open + 1..];
            let comma = if rest.trim_start().starts_with('}') {
                ""
            } else {
                ","
            };
            format!("{}\"bend\": {new_bend}{comma}{rest}", &text[..=open])
        }
    })
}

/// The byte range of the value of `key` in the top-level object of the JSON `text` (known
/// to parse).
fn top_level_value_span(text: &str, key: &str) -> Option<(usize, usize)> {
    let b = text.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    // Whether the string about to be read at depth 1 is a key (not a value).
    let mut expect_key = false;
    while i < b.len() {
        match b[i] {
            b'"' => {
                let end = string_end(b, i)?;
                if depth == 1 && expect_key {
                    let name: String = serde_json::from_str(&text[i..end]).ok()?;
                    let mut j = end;
                    while b.get(j).is_some_and(|c| c.is_ascii_whitespace() || *c == b':') {
                        j += 1;
                    }
                    if name == key {
                        return Some((j, value_end(b, j)?));
                    }
                    expect_key = false;
                    i = j;
                    continue;
                }
                i = end;
                continue;
            }
            b'{' | b'[' => {
                depth += 1;
                expect_key = depth == 1;
            }
            b'}' | b']' => depth = depth.saturating_sub(1),
            b',' if depth == 1 => expect_key = true,
            _ => {}
        }
        i += 1;
    }
    None
}

/// The index just past the string starting at `start` (a `"`).
fn string_end(b: &[u8], start: usize) -> Option<usize> {
    let mut i = start + 1;
    while i < b.len() {
        match b[i] {
            b'\\' => i += 2,
            b'"' => return Some(i + 1),
            _ => i += 1,
        }
    }
    None
}

/// The index just past the JSON value starting at `start`.
fn value_end(b: &[u8], start: usize) -> Option<usize> {
    let mut depth = 0usize;
    let mut i = start;
    while i < b.len() {
        match b[i] {
            b'"' => {
                i = string_end(b, i)?;
                if depth == 0 {
                    return Some(i);
                }
                continue;
            }
            b'{' | b'[' => depth += 1,
            b'}' | b']' => {
                if depth == 0 {
                    return Some(i);
                }
                depth -= 1;
                if depth == 0 {
                    return Some(i + 1);
                }
            }
            b',' if depth == 0 => return Some(i),
            c if depth == 0 && c.is_ascii_whitespace() => return Some(i),
            _ => {}
        }
        i += 1;
    }
    Some(i)
}

/// Writes `fields` into the rig file at `path`, which must still hold `loaded` (the bytes
/// the page shows): the backup is written whole first, then the new file replaces the old
/// by a rename. Returns the new rig and its bytes.
pub fn save(path: &Path, loaded: &[u8], fields: &Map<String, Value>) -> Result<(Rig, Vec<u8>), Refused> {
    let on_disk =
        input::read_file(path, "a toonbend/1 JSON file").map_err(|e| Refused::Conflict(format!("{e:#}")))?;
    if on_disk != loaded {
        return Err(Refused::Conflict(format!(
            "{}: the file changed on disk since the preview loaded it; nothing was written \
             (the page reloads the new file)",
            path.display()
        )));
    }
    let text =
        std::str::from_utf8(loaded).map_err(|_| Refused::Bad(format!("{}: not UTF-8", path.display())))?;
    let new = with_bend_fields(text, fields).map_err(|e| Refused::Bad(format!("{}: {e}", path.display())))?;
    let rig = rig_from_bytes(path, new.as_bytes()).map_err(|e| Refused::Bad(format!("{e:#}")))?;
    write_file(&backup_path(path), loaded, true).map_err(|e| Refused::Failed(format!("{e:#}")))?;
    write_file(path, new.as_bytes(), true).map_err(|e| Refused::Failed(format!("{e:#}")))?;
    Ok((rig, new.into_bytes()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn fields(v: Value) -> Map<String, Value> {
        match v {
            Value::Object(m) => m,
            _ => unreachable!(),
        }
    }

    #[test]
    fn the_bend_object_is_replaced_and_nothing_else_moves() {
        let text = "{\n  \"format\": \"toonbend/1\",\n  \"bend\": { \"v_max\": 250, \"alpha_deg\": 30 },\n  \"bones\": [{\"name\": \"a\", \"bend\": {\"front\": 1}}]\n}\n";
        let out = with_bend_fields(text, &fields(json!({"b_max_deg": 30.0}))).unwrap();
        assert_eq!(
            out,
            "{\n  \"format\": \"toonbend/1\",\n  \"bend\": {\"alpha_deg\":30,\"b_max_deg\":30.0,\"v_max\":250},\n  \"bones\": [{\"name\": \"a\", \"bend\": {\"front\": 1}}]\n}\n"
        );
    }

    #[test]
    fn a_rig_without_bend_gets_one_and_keys_in_strings_are_not_taken_for_it() {
        let text = "{\"name\": \"\\\"bend\\\"\", \"bones\": []}";
        let out = with_bend_fields(text, &fields(json!({"v_max": 200.0}))).unwrap();
        assert_eq!(
            out,
            "{\"bend\": {\"v_max\":200.0},\"name\": \"\\\"bend\\\"\", \"bones\": []}"
        );
        let v: Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["bend"]["v_max"], 200.0);
        assert_eq!(
            with_bend_fields("{}", &fields(json!({"v_max": 1.0}))).unwrap(),
            "{\"bend\": {\"v_max\":1.0}}"
        );
    }

    #[test]
    fn a_bend_at_the_end_and_a_bad_bend_are_handled() {
        let out = with_bend_fields(
            "{\"a\": [1, {\"bend\": 2}], \"bend\": {}}",
            &fields(json!({"v_max": 9.0})),
        )
        .unwrap();
        assert_eq!(out, "{\"a\": [1, {\"bend\": 2}], \"bend\": {\"v_max\":9.0}}");
        assert!(with_bend_fields("{\"bend\": 3}", &Map::new()).is_err());
        assert!(with_bend_fields("[1]", &Map::new()).is_err());
    }

    #[test]
    fn the_backup_sits_beside_the_rig() {
        assert_eq!(
            backup_path(Path::new("/a/walker.json")),
            Path::new("/a/walker.json.bak")
        );
    }
}
