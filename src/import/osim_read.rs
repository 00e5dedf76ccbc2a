//! Numbers of an OpenSim document read where they stand: each value
//! parsed, checked finite and within its physical range, and any error at
//! the element that holds it (`FILE:LINE:COL` of the `.osim`).

use glam::DVec3;
use roxmltree::Node;

use super::osim_model::Located;

/// The physical range a value must lie in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Range {
    /// Any finite value.
    Finite,
    /// ≥ 0.
    NonNegative,
    /// > 0.
    Positive,
    /// Within [lo, hi].
    Within(f64, f64),
}

impl Range {
    fn holds(self, v: f64) -> bool {
        v.is_finite()
            && match self {
                Range::Finite => true,
                Range::NonNegative => v >= 0.0,
                Range::Positive => v > 0.0,
                Range::Within(lo, hi) => (lo..=hi).contains(&v),
            }
    }

    fn words(self) -> String {
        match self {
            Range::Finite => "a finite number".into(),
            Range::NonNegative => "a finite number ≥ 0".into(),
            Range::Positive => "a finite number > 0".into(),
            Range::Within(lo, hi) => format!("a number within {lo} … {hi}"),
        }
    }
}

/// The child element `tag` of `n`.
pub fn child<'a, 'i>(n: Node<'a, 'i>, tag: &str) -> Option<Node<'a, 'i>> {
    n.children().find(|c| c.has_tag_name(tag))
}

/// The numbers in `n`'s child `tag`, each in `range`; `None` if there is
/// no such child.
pub fn numbers_at(
    n: Node,
    tag: &str,
    range: Range,
    at: &dyn Fn(Node, String) -> Located,
) -> Result<Option<Vec<f64>>, Located> {
    let Some(c) = child(n, tag) else {
        return Ok(None);
    };
    let text = c.text().unwrap_or_default();
    let mut out = Vec::new();
    for t in text.split_whitespace() {
        let v: f64 = t
            .parse()
            .map_err(|_| at(c, format!("<{tag}>: {t:?} is not a number")))?;
        if !range.holds(v) {
            return Err(at(c, format!("<{tag}>: {t} must be {}", range.words())));
        }
        out.push(v);
    }
    Ok(Some(out))
}

/// One number in `n`'s child `tag`; `default` when it is absent (None: it
/// must be there).
pub fn number_at(
    n: Node,
    tag: &str,
    range: Range,
    default: Option<f64>,
    at: &dyn Fn(Node, String) -> Located,
) -> Result<f64, Located> {
    match numbers_at(n, tag, range, at)? {
        None => default.ok_or_else(|| at(n, format!("no <{tag}>"))),
        Some(v) if v.len() == 1 => Ok(v[0]),
        Some(_) => Err(at(
            child(n, tag).unwrap_or(n),
            format!("<{tag}> needs one number"),
        )),
    }
}

/// Three finite numbers in `n`'s child `tag`, or `None` if absent.
pub fn vec3_at(
    n: Node,
    tag: &str,
    at: &dyn Fn(Node, String) -> Located,
) -> Result<Option<DVec3>, Located> {
    vec3_in(n, tag, Range::Finite, at)
}

/// [`vec3_at`] with each number in `range`.
pub fn vec3_in(
    n: Node,
    tag: &str,
    range: Range,
    at: &dyn Fn(Node, String) -> Located,
) -> Result<Option<DVec3>, Located> {
    match numbers_at(n, tag, range, at)? {
        None => Ok(None),
        Some(v) => match v.as_slice() {
            [a, b, c] => Ok(Some(DVec3::new(*a, *b, *c))),
            _ => Err(at(
                child(n, tag).unwrap_or(n),
                format!("<{tag}> needs 3 numbers"),
            )),
        },
    }
}

/// A `true`/`false` child, `default` when absent.
pub fn flag(
    n: Node,
    tag: &str,
    default: bool,
    at: &dyn Fn(Node, String) -> Located,
) -> Result<bool, Located> {
    match child(n, tag) {
        None => Ok(default),
        Some(c) => match c.text().unwrap_or_default().trim() {
            "true" => Ok(true),
            "false" => Ok(false),
            t => Err(at(c, format!("<{tag}>: {t:?} is neither true nor false"))),
        },
    }
}
