//! The house's walls, read from the source: no module imports from a layer above its own, and
//! no two files (nor two top-level modules) import each other, directly or round a circle.
//! `docs/architecture.md` describes the layers; this test is what keeps it true.
//!
//! Imports are read as text: every `use` tree and every inline `crate::`/`super::`/`self::`
//! path outside comments and `#[cfg(test)]` modules, resolved to the file of the longest
//! module it names. Test-only files are left out.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use crate::support::root;

/// The library's layers, lowest first, and the top-level modules in each. A module may import
/// from its own layer and the layers below it.
const LAYERS: &[(&str, &[&str])] = &[
    ("math", &["words", "bend", "smoothing", "pops"]),
    (
        "model",
        &[
            "rig2d",
            "format",
            "load",
            "error",
            "anim",
            "sbend",
            "hose",
            "line_of_action",
            "import",
            "bvh",
            "spine",
        ],
    ),
    ("solve", &["solve", "realtime"]),
    ("geometry", &["geom"]),
    ("render", &["render"]),
    ("outputs", &["encode", "export", "figure", "bench"]),
];

/// One source file: its module path and the module paths it imports.
struct Source {
    module: Vec<String>,
    imports: BTreeSet<Vec<String>>,
}

#[test]
fn no_module_imports_from_a_layer_above_it() {
    let lib = read_crate(&root().join("src"), "lib.rs");
    let layer_of = |top: &str| LAYERS.iter().position(|(_, mods)| mods.contains(&top));
    let mut wrong = Vec::new();
    for (file, source) in &lib {
        let Some(top) = source.module.first() else {
            continue; // lib.rs re-exports every layer.
        };
        let from = layer_of(top).unwrap_or_else(|| {
            panic!("{file}: module `{top}` is in no layer of LAYERS (and docs/architecture.md)")
        });
        for target in &source.imports {
            let Some(to_top) = target.first() else {
                wrong.push(format!("{file} imports through the crate root (lib.rs)"));
                continue;
            };
            if let Some(to) = layer_of(to_top)
                && to > from
            {
                wrong.push(format!(
                    "{file} ({}) imports {} ({})",
                    LAYERS[from].0,
                    target.join("::"),
                    LAYERS[to].0
                ));
            }
        }
    }
    assert!(wrong.is_empty(), "imports from above:\n{}", wrong.join("\n"));
}

#[test]
fn no_two_files_import_each_other_directly_or_round_a_circle() {
    let lib = read_crate(&root().join("src"), "lib.rs");
    let bin = read_crate(&root().join("src"), "main.rs");
    for (name, files) in [("library", &lib), ("binary", &bin)] {
        let by_module: BTreeMap<&Vec<String>, &str> =
            files.iter().map(|(f, s)| (&s.module, f.as_str())).collect();
        let file_graph: BTreeMap<&str, BTreeSet<&str>> = files
            .iter()
            .map(|(f, s)| {
                let to = s
                    .imports
                    .iter()
                    .filter_map(|m| by_module.get(m).copied())
                    .filter(|t| t != f)
                    .collect();
                (f.as_str(), to)
            })
            .collect();
        let circles = knots(&file_graph);
        assert!(
            circles.is_empty(),
            "{name}: files that import round a circle, each with one circle through it:\n{}",
            circles.join("\n")
        );
        // The same between top-level modules, each taken as a whole.
        let mut module_graph: BTreeMap<&str, BTreeSet<&str>> = BTreeMap::new();
        for s in files.values() {
            let Some(from) = s.module.first() else { continue };
            let entry = module_graph.entry(from.as_str()).or_default();
            for to in s.imports.iter().filter_map(|m| m.first()) {
                if to != from {
                    entry.insert(to.as_str());
                }
            }
        }
        let circles = knots(&module_graph);
        assert!(
            circles.is_empty(),
            "{name}: modules that import round a circle:\n{}",
            circles.join("\n")
        );
    }
}

#[test]
fn the_reader_finds_imports_and_circles() {
    // The test's own parts, on cases small enough to check by eye.
    let mut paths = use_paths("use super::{a, b::{c, d as e}, self as f};");
    paths.extend(use_paths("pub(crate) use crate::x::*;"));
    let want: Vec<Vec<&str>> = vec![
        vec!["super", "a"],
        vec!["super", "b", "c"],
        vec!["super", "b", "d"],
        vec!["super"],
        vec!["crate", "x"],
    ];
    assert_eq!(paths, want.iter().map(|p| to_strings(p)).collect::<Vec<_>>());
    let stripped =
        strip("a\n// crate::hidden\nb /// crate::doc\n#[cfg(test)]\nmod tests {\n use crate::t;\n}\nc");
    assert!(!stripped.contains("hidden") && !stripped.contains("doc") && !stripped.contains("crate::t"));
    assert!(stripped.contains('a') && stripped.contains('c'));
    let g: BTreeMap<&str, BTreeSet<&str>> = [
        ("a", BTreeSet::from(["b"])),
        ("b", BTreeSet::from(["c"])),
        ("c", BTreeSet::from(["a"])),
    ]
    .into();
    assert_eq!(find_circle(&g).unwrap(), vec!["a", "b", "c", "a"]);
    let line: BTreeMap<&str, BTreeSet<&str>> = [("a", BTreeSet::from(["b"])), ("b", BTreeSet::new())].into();
    assert!(find_circle(&line).is_none());
}

fn to_strings(p: &[&str]) -> Vec<String> {
    p.iter().map(|s| (*s).to_string()).collect()
}

/// Every non-test file of the crate rooted at `src/ROOT`, by path relative to `src/`.
fn read_crate(src: &Path, root_file: &str) -> BTreeMap<String, Source> {
    let mut files = BTreeMap::new();
    let mut todo = vec![(src.join(root_file), Vec::<String>::new())];
    while let Some((path, module)) = todo.pop() {
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let code = strip(&text);
        // Child modules declared in this file: `mod x;` lives in x.rs or x/mod.rs beside it.
        let dir = if module.is_empty() || path.file_name().is_some_and(|n| n == "mod.rs") {
            path.parent().unwrap().to_path_buf()
        } else {
            path.with_extension("")
        };
        let mut children = BTreeSet::new();
        for line in code.lines() {
            let line = line.trim();
            let decl = line
                .strip_prefix("pub(crate) ")
                .or(line.strip_prefix("pub "))
                .unwrap_or(line);
            if let Some(name) = decl.strip_prefix("mod ").and_then(|r| r.strip_suffix(';')) {
                let name = name.trim().to_string();
                let file = [dir.join(format!("{name}.rs")), dir.join(&name).join("mod.rs")]
                    .into_iter()
                    .find(|f| f.exists())
                    .unwrap_or_else(|| panic!("{}: no file for `mod {name}`", path.display()));
                let mut m = module.clone();
                m.push(name.clone());
                children.insert(name);
                todo.push((file, m));
            }
        }
        let mut imports = BTreeSet::new();
        for raw in paths_in(&code) {
            if let Some(target) = resolve(&raw, &module, &children) {
                imports.insert(target);
            }
        }
        let shown = path.strip_prefix(src).unwrap().display().to_string();
        files.insert(shown, Source { module, imports });
    }
    // Keep only targets that are modules of this crate, cut to the longest one named.
    let modules: BTreeSet<Vec<String>> = files.values().map(|s| s.module.clone()).collect();
    for s in files.values_mut() {
        s.imports = s
            .imports
            .iter()
            .filter_map(|p| {
                (0..=p.len())
                    .rev()
                    .map(|n| p[..n].to_vec())
                    .find(|m| modules.contains(m))
            })
            .filter(|m| *m != s.module)
            .collect();
    }
    files
}

/// A path as written, made absolute from the module it is written in: `crate::`, `super::`,
/// `self::`, or a child module's name; `None` for other crates.
fn resolve(raw: &[String], module: &[String], children: &BTreeSet<String>) -> Option<Vec<String>> {
    let mut base: Vec<String> = module.to_vec();
    let mut rest = raw;
    match raw.first().map(String::as_str) {
        Some("crate") => {
            base.clear();
            rest = &raw[1..];
        }
        Some("self") => rest = &raw[1..],
        Some("super") => {
            while rest.first().is_some_and(|s| s == "super") {
                base.pop();
                rest = &rest[1..];
            }
        }
        Some(first) if children.contains(first) => {}
        _ => return None,
    }
    base.extend(rest.iter().cloned());
    Some(base)
}

/// The code of a file without comments and without `#[cfg(test)]` items.
fn strip(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut lines = text.lines();
    while let Some(line) = lines.next() {
        let trimmed = line.trim_start();
        if trimmed.starts_with("#[cfg(test)]") {
            // Skip the item that follows: to its `;`, or to the brace that closes it.
            let mut depth = 0i32;
            let mut opened = false;
            for next in lines.by_ref() {
                depth += next.matches('{').count() as i32 - next.matches('}').count() as i32;
                opened |= next.contains('{');
                if (opened && depth <= 0) || (!opened && next.trim_end().ends_with(';')) {
                    break;
                }
            }
            continue;
        }
        let code = match line.find("//") {
            Some(at) if !line[..at].contains('"') => &line[..at],
            _ => line,
        };
        out.push_str(code);
        out.push('\n');
    }
    out
}

/// Every path a file names: its `use` trees, then inline `crate::`, `super::` and `self::`
/// paths.
fn paths_in(code: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let mut rest = code;
    // The code outside `use` declarations, for the inline paths.
    let mut inline = String::with_capacity(code.len());
    while let Some(at) = find_word(rest, "use") {
        let after = &rest[at + 3..];
        let Some(end) = after.find(';') else { break };
        out.extend(use_paths(&rest[at..at + 3 + end + 1]));
        inline.push_str(&rest[..at]);
        rest = &after[end + 1..];
    }
    inline.push_str(rest);
    let code = inline.as_str();
    for start in ["crate::", "super::", "self::"] {
        let mut from = 0;
        while let Some(at) = code[from..].find(start) {
            let at = from + at;
            from = at + start.len();
            if code[..at]
                .chars()
                .next_back()
                .is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':')
            {
                continue;
            }
            let path: String = code[at..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':')
                .collect();
            let segments: Vec<String> = path
                .split("::")
                .filter(|s| !s.is_empty())
                .map(str::to_string)
                .collect();
            out.push(segments);
        }
    }
    out
}

/// The byte offset of `word` standing alone (not inside an identifier).
fn find_word(text: &str, word: &str) -> Option<usize> {
    let mut from = 0;
    while let Some(at) = text[from..].find(word) {
        let at = from + at;
        let before = text[..at].chars().next_back();
        let after = text[at + word.len()..].chars().next();
        let alone = |c: Option<char>| !c.is_some_and(|c| c.is_alphanumeric() || c == '_');
        if alone(before) && after.is_some_and(char::is_whitespace) {
            return Some(at);
        }
        from = at + word.len();
    }
    None
}

/// The full paths of a `use` declaration, `as` renames and globs dropped to their module.
fn use_paths(decl: &str) -> Vec<Vec<String>> {
    let body = decl
        .trim()
        .trim_start_matches("pub(crate) ")
        .trim_start_matches("pub ");
    let body = body.trim_start_matches("use").trim().trim_end_matches(';');
    let tokens: Vec<String> = tokenize(body);
    let mut out = Vec::new();
    let mut at = 0;
    tree(&tokens, &mut at, Vec::new(), &mut out);
    out
}

fn tokenize(s: &str) -> Vec<String> {
    let mut tokens = Vec::new();
    let mut word = String::new();
    let mut chars = s.chars().peekable();
    while let Some(c) = chars.next() {
        if c.is_alphanumeric() || c == '_' {
            word.push(c);
            continue;
        }
        if !word.is_empty() {
            tokens.push(std::mem::take(&mut word));
        }
        match c {
            ':' if chars.peek() == Some(&':') => {
                chars.next();
                tokens.push("::".into());
            }
            '{' | '}' | ',' | '*' => tokens.push(c.to_string()),
            _ => {}
        }
    }
    if !word.is_empty() {
        tokens.push(word);
    }
    tokens
}

/// Parses one use tree at `tokens[*at]`, with `prefix` before it.
fn tree(tokens: &[String], at: &mut usize, mut prefix: Vec<String>, out: &mut Vec<Vec<String>>) {
    while let Some(t) = tokens.get(*at) {
        match t.as_str() {
            "{" => {
                *at += 1;
                loop {
                    tree(tokens, at, prefix.clone(), out);
                    match tokens.get(*at).map(String::as_str) {
                        Some(",") => *at += 1,
                        Some("}") => {
                            *at += 1;
                            break;
                        }
                        _ => break,
                    }
                    if tokens.get(*at).map(String::as_str) == Some("}") {
                        *at += 1;
                        break;
                    }
                }
                return;
            }
            "::" => *at += 1,
            "*" => {
                *at += 1;
                out.push(prefix);
                return;
            }
            "," | "}" => {
                out.push(prefix);
                return;
            }
            "as" => {
                *at += 2;
                out.push(prefix);
                return;
            }
            "self" if !prefix.is_empty() => *at += 1,
            word => {
                prefix.push(word.to_string());
                *at += 1;
            }
        }
    }
    out.push(prefix);
}

/// Every knot of `graph` (a set of nodes each reachable from the others), shown as one circle
/// through its first node: removing a circle's edges one at a time finds the next.
fn knots(graph: &BTreeMap<&str, BTreeSet<&str>>) -> Vec<String> {
    let mut g = graph.clone();
    let mut out = Vec::new();
    while let Some(circle) = find_circle(&g) {
        out.push(circle.join(" -> "));
        // Cut the circle's first edge and look again.
        if let Some(to) = g.get_mut(circle[0]) {
            to.remove(circle[1]);
        }
        if out.len() > 50 {
            break;
        }
    }
    out
}

/// A circle in `graph` (its nodes, the first repeated at the end), if there is one.
fn find_circle<'a>(graph: &BTreeMap<&'a str, BTreeSet<&'a str>>) -> Option<Vec<&'a str>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Open,
        Done,
    }
    fn visit<'a>(
        node: &'a str,
        graph: &BTreeMap<&'a str, BTreeSet<&'a str>>,
        marks: &mut BTreeMap<&'a str, Mark>,
        stack: &mut Vec<&'a str>,
    ) -> Option<Vec<&'a str>> {
        marks.insert(node, Mark::Open);
        stack.push(node);
        for &next in graph.get(node).into_iter().flatten() {
            match marks.get(next).copied().unwrap_or(Mark::New) {
                Mark::Open => {
                    let from = stack.iter().position(|&n| n == next).unwrap();
                    let mut circle = stack[from..].to_vec();
                    circle.push(next);
                    return Some(circle);
                }
                Mark::New => {
                    if let Some(c) = visit(next, graph, marks, stack) {
                        return Some(c);
                    }
                }
                Mark::Done => {}
            }
        }
        stack.pop();
        marks.insert(node, Mark::Done);
        None
    }
    let mut marks = BTreeMap::new();
    for &node in graph.keys() {
        if marks.get(node).copied().unwrap_or(Mark::New) == Mark::New
            && let Some(c) = visit(node, graph, &mut marks, &mut Vec::new())
        {
            return Some(c);
        }
    }
    None
}
