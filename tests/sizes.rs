//! Small rooms: no file in `src/` over 500 lines and no function over 80
//! lines, except the few listed here by name, each with its reason.

#[path = "common/source.rs"]
mod source;

use std::path::Path;

use source::rust_files;

const MAX_FILE_LINES: usize = 500;
const MAX_FN_LINES: usize = 80;

/// Files allowed over 500 lines, and why.
const LONG_FILES: &[(&str, &str)] = &[];

/// Functions allowed over 80 lines (`file::name`), and why.
const LONG_FNS: &[(&str, &str)] = &[];

fn sources() -> Vec<(String, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    rust_files(&root.join("src"))
        .into_iter()
        .map(|f| {
            let rel = f
                .strip_prefix(root)
                .expect("under the crate")
                .to_string_lossy()
                .replace('\\', "/");
            (rel, std::fs::read_to_string(&f).expect("readable source"))
        })
        .collect()
}

/// The name of the function a line starts, if it starts one with a body.
fn fn_name(line: &str) -> Option<String> {
    let t = line.trim_start();
    let mut rest = t;
    for prefix in [
        "pub(crate) ",
        "pub(super) ",
        "pub(in crate::app) ",
        "pub ",
        "const ",
        "async ",
        "unsafe ",
    ] {
        rest = rest.strip_prefix(prefix).unwrap_or(rest);
    }
    let rest = rest.strip_prefix("fn ")?;
    let name: String = rest
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
        .collect();
    (!name.is_empty() && !t.ends_with(';')).then_some(name)
}

/// Every function in `text` with its length in lines (rustfmt's layout:
/// the body closes with `}` at the indentation of `fn`).
fn functions(text: &str) -> Vec<(String, usize)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        let Some(name) = fn_name(l) else { continue };
        let indent = l.len() - l.trim_start().len();
        let close = format!("{}}}", " ".repeat(indent));
        if l.trim_end().ends_with('}') {
            continue; // a one-line function
        }
        if let Some(end) = lines[i + 1..].iter().position(|x| x.trim_end() == close) {
            out.push((name, end + 2));
        }
    }
    out
}

#[test]
fn no_file_is_over_500_lines() {
    let mut long = Vec::new();
    for (path, text) in sources() {
        let n = text.lines().count();
        let allowed = LONG_FILES.iter().any(|(f, _)| *f == path);
        if n > MAX_FILE_LINES && !allowed {
            long.push(format!("{path}: {n} lines"));
        }
    }
    assert!(long.is_empty(), "files over {MAX_FILE_LINES} lines (split them, or list them in LONG_FILES with a reason):\n{}", long.join("\n"));
}

#[test]
fn no_function_is_over_80_lines() {
    let mut long = Vec::new();
    for (path, text) in sources() {
        for (name, n) in functions(&text) {
            let key = format!("{path}::{name}");
            let allowed = LONG_FNS.iter().any(|(f, _)| *f == key);
            if n > MAX_FN_LINES && !allowed {
                long.push(format!("{key}: {n} lines"));
            }
        }
    }
    assert!(long.is_empty(), "functions over {MAX_FN_LINES} lines (split them, or list them in LONG_FNS with a reason):\n{}", long.join("\n"));
}

#[test]
fn the_exceptions_still_exist_and_are_still_long() {
    let src = sources();
    for (f, why) in LONG_FILES {
        assert!(!why.is_empty(), "{f}: give the reason");
        let n = src
            .iter()
            .find(|(p, _)| p == f)
            .map(|(_, t)| t.lines().count());
        assert!(
            n.is_some_and(|n| n > MAX_FILE_LINES),
            "{f} is listed as long but is {n:?} lines: remove it from LONG_FILES"
        );
    }
    for (key, why) in LONG_FNS {
        assert!(!why.is_empty(), "{key}: give the reason");
        let (file, name) = key.rsplit_once("::").expect("file::name");
        let n = src
            .iter()
            .filter(|(p, _)| p == file)
            .flat_map(|(_, t)| functions(t))
            .filter(|(f, _)| f == name)
            .map(|(_, n)| n)
            .max();
        assert!(
            n.is_some_and(|n| n > MAX_FN_LINES),
            "{key} is listed as long but is {n:?} lines: remove it from LONG_FNS"
        );
    }
}

#[test]
fn the_counter_counts_a_function() {
    let text = "fn a() {\n    let x = 1;\n}\n\n    pub fn b(\n        y: u8,\n    ) -> u8 {\n        y\n    }\nfn c() {}\n";
    assert_eq!(
        functions(text),
        vec![("a".to_string(), 3), ("b".to_string(), 5)]
    );
}

/// The scans can fail: a synthetic file of 501 lines and a function of 81
/// are found, a one-line function and a short one are not.
#[test]
fn the_scans_find_what_is_too_long() {
    let body: String = (0..79).map(|i| format!("    let x{i} = {i};\n")).collect();
    let long = format!("fn long_one() {{\n{body}}}\n");
    let short = "fn short() {\n    let y = 1;\n}\nfn one_line() { }\n";
    let found = functions(&(long.clone() + short));
    assert_eq!(
        found.iter().find(|f| f.0 == "long_one").map(|f| f.1),
        Some(81)
    );
    assert!(found.iter().all(|f| f.0 != "one_line"));
    assert!(found
        .iter()
        .any(|(name, n)| name == "short" && *n <= MAX_FN_LINES));
    assert!(functions(&long).iter().any(|(_, n)| *n > MAX_FN_LINES));
    let file = "//\n".repeat(MAX_FILE_LINES + 1);
    assert!(file.lines().count() > MAX_FILE_LINES);
}
