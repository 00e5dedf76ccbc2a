//! The physics core's layers import one way, bottom to top
//! (ARCHITECTURE.md §Layers): every `crate::core::…` and `super::…` path in
//! a file of `src/core` must name a module of its own layer or one below.
//! Also: no import circle between the core's modules, no two files
//! anywhere in `src` that import each other, and the app never names the
//! web shell (the shell knows the app, not the reverse).

use std::collections::{BTreeMap, BTreeSet};
#[path = "common/source.rs"]
mod source;

use std::path::Path;

use source::rust_files;

/// The layers, bottom (0) to top, by name.
const LAYER_NAMES: &[&str] = &[
    "ids and units",
    "pure geometry",
    "errors",
    "model",
    "kinematics",
    "muscle paths",
    "statics",
    "analyses",
    "report",
    "the model interface",
];

/// The core's own modules → layer; the longest prefix wins. A file may say
/// its layer instead in a `//! Layer: NAME` line (every file of a model's
/// own folder, as `core/chain/`, does), which wins over this list.
const LAYERS: &[(&str, &str)] = &[
    ("core::ids", "ids and units"),
    ("core::options", "ids and units"),
    ("core::rng", "ids and units"),
    ("core::linalg", "ids and units"),
    ("core::wrap::geometry", "pure geometry"),
    ("core::error", "errors"),
    ("core::model", "model"),
    ("core::coupling", "model"),
    ("core::muscle", "model"),
    ("core::kinematics", "kinematics"),
    ("core::wrap", "muscle paths"),
    ("core::statics", "statics"),
    ("core::criterion", "statics"),
    ("core::qp", "statics"),
    ("core::capacity", "analyses"),
    ("core::sweep", "analyses"),
    ("core::strength", "analyses"),
    ("core::validity", "analyses"),
    ("core::sensitivity", "analyses"),
    ("core::table1", "analyses"),
    ("core::report", "report"),
    ("core::models", "the model interface"),
];

/// The layers the core's files say of themselves (`//! Layer: NAME`):
/// module → name.
fn declared_layers() -> BTreeMap<String, String> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut out = BTreeMap::new();
    for f in rust_files(&src.join("core")) {
        let text = std::fs::read_to_string(&f).expect("readable source");
        let said = text
            .lines()
            .take_while(|l| l.starts_with("//!"))
            .find_map(|l| l.strip_prefix("//! Layer: "));
        if let Some(said) = said {
            let name = said
                .split(" (")
                .next()
                .unwrap_or(said)
                .trim_end_matches('.');
            out.insert(module_of(&src, &f), name.to_string());
        }
    }
    out
}

/// `module`'s layer: (number, name, the module or prefix that gave it).
fn layer_of(module: &str) -> Option<(usize, &'static str, String)> {
    thread_local! {
        static DECLARED: BTreeMap<String, String> = declared_layers();
    }
    let within = |p: &str| module == p || module.starts_with(&format!("{p}::"));
    let declared = DECLARED.with(|d| {
        d.iter()
            .filter(|(m, _)| within(m))
            .max_by_key(|(m, _)| m.len())
            .map(|(m, n)| (m.clone(), n.clone()))
    });
    let (prefix, name) = match declared {
        Some(d) => d,
        None => LAYERS
            .iter()
            .filter(|(p, _)| within(p))
            .max_by_key(|(p, _)| p.len())
            .map(|(p, n)| (p.to_string(), n.to_string()))?,
    };
    let number = LAYER_NAMES.iter().position(|n| *n == name)?;
    Some((number, LAYER_NAMES[number], prefix))
}

/// `src/core/wrap/path.rs` → `core::wrap::path`; `…/mod.rs` → its folder.
fn module_of(src: &Path, file: &Path) -> String {
    let rel = file.strip_prefix(src).expect("under src");
    let mut parts: Vec<String> = rel
        .iter()
        .map(|c| c.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if parts.last().is_some_and(|l| l == "mod") {
        parts.pop();
    }
    parts.join("::")
}

/// The code of a file without comments and string literals (so a doc
/// example or a message does not count as an import).
fn code_only(text: &str) -> String {
    let mut out = String::new();
    for line in text.lines() {
        let mut l = line.to_string();
        if let Some(i) = l.find("//") {
            l.truncate(i);
        }
        let mut cleaned = String::new();
        let mut in_str = false;
        let mut prev = ' ';
        for ch in l.chars() {
            if ch == '"' && prev != '\\' && prev != '\'' {
                in_str = !in_str;
            } else if !in_str {
                cleaned.push(ch);
            }
            prev = ch;
        }
        out.push_str(&cleaned);
        out.push('\n');
    }
    out
}

/// The leading lower-case path of `s` (module names; a function's name
/// may end it, which resolves to its module's layer all the same), e.g.
/// `a::b::C` → `a::b`.
fn leading_modules(s: &str) -> Vec<String> {
    let mut mods = Vec::new();
    for seg in s.split("::") {
        let ident: String = seg
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        if ident.is_empty()
            || ident.starts_with(|c: char| c.is_ascii_uppercase())
            || ident == "self"
        {
            break;
        }
        let last = seg.len() > ident.len();
        mods.push(ident);
        if last {
            break;
        }
    }
    mods
}

/// Every module `code` of module `me` refers to through `crate::core::` or
/// `super::` (braced groups expanded one level).
fn references(me: &str, code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut push = |base: Vec<String>, rest: &str| {
        let rest = rest.trim_start();
        if let Some(group) = rest.strip_prefix('{') {
            let end = group.find('}').unwrap_or(group.len());
            for item in group[..end].split(',') {
                let mut m = base.clone();
                m.extend(leading_modules(item.trim()));
                out.insert(m.join("::"));
            }
        } else {
            let mut m = base.clone();
            m.extend(leading_modules(rest));
            out.insert(m.join("::"));
        }
    };
    for (i, _) in code.match_indices("crate::") {
        push(Vec::new(), &code[i + "crate::".len()..]);
    }
    let me_parts: Vec<&str> = me.split("::").collect();
    let mut i = 0;
    while let Some(j) = code[i..].find("super::") {
        let start = i + j;
        // A `super::` inside a longer path (`crate::x::super::`) never occurs.
        let mut rest = &code[start..];
        let mut ups = 0;
        while let Some(r) = rest.strip_prefix("super::") {
            ups += 1;
            rest = r;
        }
        if ups <= me_parts.len() {
            let base: Vec<String> = me_parts[..me_parts.len() - ups]
                .iter()
                .map(|s| s.to_string())
                .collect();
            push(base, rest);
        }
        i = start + "super::".len() * ups.max(1);
    }
    out
}

fn core_references() -> Vec<(String, String)> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let files = rust_files(&src.join("core"));
    let mut edges = Vec::new();
    for f in files {
        let me = module_of(&src, &f);
        if me == "core" {
            continue; // the root only declares and re-exports
        }
        let text = std::fs::read_to_string(&f).expect("readable source");
        // `#[cfg(test)]` modules may use anything.
        let text = text.split("#[cfg(test)]").next().unwrap_or("").to_string();
        for r in references(&me, &code_only(&text)) {
            if r != me && r.starts_with("core::") {
                edges.push((me.clone(), r));
            }
        }
    }
    edges
}

#[test]
fn every_core_file_imports_only_its_layer_or_below() {
    let mut upward = Vec::new();
    let mut unknown = BTreeSet::new();
    for (from, to) in core_references() {
        let (Some(a), Some(b)) = (layer_of(&from), layer_of(&to)) else {
            unknown.insert(if layer_of(&from).is_none() { from } else { to });
            continue;
        };
        if b.0 > a.0 {
            upward.push(format!("{from} ({}) → {to} ({})", a.1, b.1));
        }
    }
    assert!(
        unknown.is_empty(),
        "modules with no layer in tests/layers.rs: {unknown:?}"
    );
    assert!(upward.is_empty(), "upward imports:\n{}", upward.join("\n"));
}

/// A circle in `graph`, if it has one (depth-first search for a back edge).
fn find_cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        n: &str,
        g: &BTreeMap<String, BTreeSet<String>>,
        state: &mut BTreeMap<String, u8>,
        path: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        match state.get(n) {
            Some(1) => {
                let at = path.iter().position(|p| p == n).unwrap_or(0);
                let mut c = path[at..].to_vec();
                c.push(n.to_string());
                return Some(c);
            }
            Some(2) => return None,
            _ => {}
        }
        state.insert(n.to_string(), 1);
        path.push(n.to_string());
        for m in g.get(n).into_iter().flatten() {
            if let Some(c) = visit(m, g, state, path) {
                return Some(c);
            }
        }
        path.pop();
        state.insert(n.to_string(), 2);
        None
    }
    let mut state = BTreeMap::new();
    graph
        .keys()
        .find_map(|n| visit(n, graph, &mut state, &mut Vec::new()))
}

#[test]
fn the_core_modules_import_each_other_without_a_circle() {
    // Between layer entries (e.g. core::wrap::geometry, core::model).
    let mut layers: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (from, to) in core_references() {
        let (Some(a), Some(b)) = (layer_of(&from), layer_of(&to)) else {
            continue;
        };
        if a.2 != b.2 {
            layers
                .entry(a.2.to_string())
                .or_default()
                .insert(b.2.to_string());
        }
    }
    if let Some(c) = find_cycle(&layers) {
        panic!("import circle: {}", c.join(" → "));
    }
}

/// File → the files it imports, from module references: each reference
/// resolved to the file that holds it, a module and its own parent aside
/// (a folder's mod.rs declares its files, which use its types).
fn file_graph(
    modules: &BTreeSet<String>,
    edges: Vec<(String, String)>,
) -> BTreeMap<String, BTreeSet<String>> {
    let file_of = |m: &str| {
        let mut m = m.to_string();
        while !modules.contains(&m) {
            match m.rfind("::") {
                Some(i) => m.truncate(i),
                None => return None,
            }
        }
        Some(m)
    };
    let nested =
        |a: &str, b: &str| a.starts_with(&format!("{b}::")) || b.starts_with(&format!("{a}::"));
    let mut files: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (from, to) in edges {
        let Some(to) = file_of(&to) else { continue };
        if from != to && !nested(&from, &to) {
            files.entry(from).or_default().insert(to);
        }
    }
    files
}

#[test]
fn no_two_files_of_the_core_import_each_other() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let modules: BTreeSet<String> = rust_files(&src.join("core"))
        .iter()
        .map(|f| module_of(&src, f))
        .collect();
    let files = file_graph(&modules, core_references());
    if let Some(c) = find_cycle(&files) {
        panic!("import circle between files: {}", c.join(" → "));
    }
}

/// Every file-to-file reference in `src` (the crate root and `main.rs`
/// aside), as module paths.
fn src_references() -> (BTreeSet<String>, Vec<(String, String)>) {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let files = rust_files(&src);
    let modules: BTreeSet<String> = files.iter().map(|f| module_of(&src, f)).collect();
    let mut edges = Vec::new();
    for f in files {
        let me = module_of(&src, &f);
        if me == "lib" || me == "main" {
            continue;
        }
        let text = std::fs::read_to_string(&f).expect("readable source");
        let text = text.split("#[cfg(test)]").next().unwrap_or("").to_string();
        for r in references(&me, &code_only(&text)) {
            edges.push((me.clone(), r));
        }
    }
    (modules, edges)
}

#[test]
fn no_two_files_anywhere_in_src_import_each_other() {
    // As for the core: a module and its own folder's mod.rs aside.
    let (modules, edges) = src_references();
    let files = file_graph(&modules, edges);
    assert!(
        files.len() > 100,
        "the scan found {} files that import others",
        files.len()
    );
    if let Some(c) = find_cycle(&files) {
        panic!("import circle between files: {}", c.join(" → "));
    }
}

#[test]
fn the_app_never_names_the_web_shell() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let files = rust_files(&src.join("app"));
    for f in files {
        let code = code_only(&std::fs::read_to_string(&f).expect("readable source"));
        assert!(
            !code.contains("crate::web"),
            "{} names crate::web: the web shell knows the app, the app not the shell",
            f.display()
        );
    }
}

#[test]
fn the_reference_parser_reads_groups_and_super() {
    let r = references(
        "core::wrap::path",
        "use super::{geometry::Arc, PathMode};\nuse crate::core::model::{Model, Unknown};\nuse super::super::ids::Angle;",
    );
    let want: BTreeSet<String> = [
        "core::wrap::geometry",
        "core::wrap",
        "core::model",
        "core::ids",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    assert_eq!(r, want);
    assert_eq!(
        layer_of("core::wrap::geometry::sphere").map(|l| l.0),
        Some(1)
    );
    assert_eq!(layer_of("core::wrap::path").map(|l| l.0), Some(5));
}
