//! The point-file parser of the CLI contract (`shared/CLI-CONTRACT.md`, "Input points").
//!
//! # Format
//! UTF-8 text, a leading byte-order mark skipped. One point per line: two finite decimal numbers
//! `x y`, separated by whitespace (space, tab, vertical tab, form feed) and/or **one** comma.
//! Line ends are `\n` or `\r\n`. Blank lines, and lines whose first non-blank character is `#`,
//! are skipped; text after a `#` that follows the two numbers is a comment.
//!
//! A number is `[+-]? (D+ ('.' D*)? | '.' D+) ([eE] [+-]? D+)?` with `D` an ASCII digit, rounded
//! to the nearest `f64` (round half to even, by `<f64 as FromStr>::from_str`, which is correctly rounded).
//! A value that underflows becomes 0 or a subnormal; a value that overflows is an error.
//! The grammar is checked here before `f64::from_str` sees the token, because `from_str` accepts
//! more than the contract (`inf`, `infinity`, `nan` in any case).
//!
//! # Errors
//! Every rule the input breaks is an [`InputError`] variant that names the 1-based *physical*
//! line (blank and comment lines count). The parser never panics, whatever the bytes.
//!
//! # Example
//! ```
//! use lune_io::points::parse_points;
//! let pts = parse_points(b"# a square\n0 0\n1,0\r\n1 1 # corner\n\n0, 1\n").unwrap();
//! assert_eq!(pts.len(), 4);
//! assert_eq!((pts[3].x, pts[3].y), (0.0, 1.0));
//! assert!(parse_points(b"0 0\n1 nan\n").unwrap_err().to_string().contains("line 2"));
//! ```

use std::fmt;
use std::io::Read;
use std::path::{Path, PathBuf};

use lune_predicates::Point;

/// The longest piece of an offending token quoted in a message (longer ones are cut).
const QUOTE_LIMIT: usize = 40;

/// Why a point file was rejected. Each line-level variant carries the 1-based physical line.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum InputError {
    /// The bytes are not UTF-8 (the first invalid byte is on `line`).
    InvalidUtf8 {
        /// 1-based physical line of the first invalid byte.
        line: usize,
    },
    /// A token is not a number of the contract's forms (hexadecimal, `_`, letters, ...).
    InvalidNumber {
        /// 1-based physical line.
        line: usize,
        /// The token, cut to a few dozen characters.
        token: String,
    },
    /// `nan`, `inf` or `infinity` (any case, any sign): coordinates must be finite.
    NotFinite {
        /// 1-based physical line.
        line: usize,
        /// The token.
        token: String,
    },
    /// A well-formed number whose value overflows `f64` (e.g. `1e999`).
    Overflow {
        /// 1-based physical line.
        line: usize,
        /// The token, cut to a few dozen characters.
        token: String,
    },
    /// A point line with fewer or more than two numbers.
    WrongCount {
        /// 1-based physical line.
        line: usize,
        /// How many numbers the line holds.
        found: usize,
    },
    /// Two commas with nothing but whitespace between them (`1,,2`).
    EmptySeparator {
        /// 1-based physical line.
        line: usize,
    },
    /// A comma before the first number.
    LeadingComma {
        /// 1-based physical line.
        line: usize,
    },
    /// A comma after the last number.
    TrailingComma {
        /// 1-based physical line.
        line: usize,
    },
    /// A character that is neither part of a number, a separator, nor a comment start, and is
    /// not inside a number token either (a control character such as a lone `\r`, a
    /// byte-order mark after the start of the file, non-ASCII whitespace).
    UnexpectedChar {
        /// 1-based physical line.
        line: usize,
        /// The character.
        ch: char,
    },
    /// The input has no point line where points are required.
    NoPoints,
}

impl InputError {
    /// The 1-based physical line at fault, if one is.
    pub fn line(&self) -> Option<usize> {
        match *self {
            InputError::InvalidUtf8 { line }
            | InputError::InvalidNumber { line, .. }
            | InputError::NotFinite { line, .. }
            | InputError::Overflow { line, .. }
            | InputError::WrongCount { line, .. }
            | InputError::EmptySeparator { line }
            | InputError::LeadingComma { line }
            | InputError::TrailingComma { line }
            | InputError::UnexpectedChar { line, .. } => Some(line),
            InputError::NoPoints => None,
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InputError::InvalidUtf8 { line } => write!(f, "line {line}: invalid UTF-8"),
            InputError::InvalidNumber { line, token } => {
                write!(f, "line {line}: `{token}` is not a decimal number")
            }
            InputError::NotFinite { line, token } => {
                write!(
                    f,
                    "line {line}: `{token}` is not finite (nan, inf are not coordinates)"
                )
            }
            InputError::Overflow { line, token } => {
                write!(f, "line {line}: `{token}` overflows f64")
            }
            InputError::WrongCount { line, found } => {
                write!(f, "line {line}: expected two numbers `x y`, found {found}")
            }
            InputError::EmptySeparator { line } => {
                write!(f, "line {line}: empty separator (two commas)")
            }
            InputError::LeadingComma { line } => {
                write!(f, "line {line}: comma before the first number")
            }
            InputError::TrailingComma { line } => {
                write!(f, "line {line}: comma after the last number")
            }
            InputError::UnexpectedChar { line, ch: '\r' } => write!(
                f,
                "line {line}: unexpected character '\\r' (a lone carriage return is not a line \
                 end: use \\n or \\r\\n)"
            ),
            InputError::UnexpectedChar { line, ch } => {
                write!(f, "line {line}: unexpected character {:?}", ch)
            }
            InputError::NoPoints => write!(f, "the input has no points"),
        }
    }
}

impl std::error::Error for InputError {}

/// Where points come from: a file, or standard input (`-`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Source {
    /// Standard input, named `-` on the command line.
    Stdin,
    /// A file path.
    File(PathBuf),
}

impl Source {
    /// `-` is standard input; anything else is a path.
    pub fn from_arg(arg: &str) -> Self {
        if arg == "-" {
            Source::Stdin
        } else {
            Source::File(PathBuf::from(arg))
        }
    }

    /// Reads every byte of the source.
    ///
    /// # Errors
    /// The I/O error, with the path (a missing file is a usage error for the CLI).
    pub fn read(&self) -> Result<Vec<u8>, ReadError> {
        match self {
            Source::Stdin => {
                let mut buf = Vec::new();
                std::io::stdin()
                    .lock()
                    .read_to_end(&mut buf)
                    .map_err(|e| ReadError {
                        path: None,
                        error: e.to_string(),
                    })?;
                Ok(buf)
            }
            Source::File(path) => std::fs::read(path).map_err(|e| ReadError {
                path: Some(path.clone()),
                error: e.to_string(),
            }),
        }
    }
}

/// A source that could not be read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ReadError {
    /// The file, or `None` for standard input.
    pub path: Option<PathBuf>,
    /// The operating system's message.
    pub error: String,
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.path {
            Some(p) => write!(f, "cannot read {}: {}", display_path(p), self.error),
            None => write!(f, "cannot read standard input: {}", self.error),
        }
    }
}

impl std::error::Error for ReadError {}

fn display_path(p: &Path) -> String {
    p.display().to_string()
}

/// Parses a point file; an input with no point line is [`InputError::NoPoints`].
///
/// # Errors
/// The first rule the input breaks, top to bottom (see [`InputError`]).
pub fn parse_points(bytes: &[u8]) -> Result<Vec<Point>, InputError> {
    let points = parse_point_lines(bytes)?;
    if points.is_empty() {
        return Err(InputError::NoPoints);
    }
    Ok(points)
}

/// Parses a point file that may hold no point at all (an empty vector then).
///
/// # Errors
/// The first rule the input breaks, top to bottom (see [`InputError`]).
pub fn parse_point_lines(bytes: &[u8]) -> Result<Vec<Point>, InputError> {
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let text = match std::str::from_utf8(bytes) {
        Ok(t) => t,
        Err(e) => {
            // Lines before the first bad byte are valid UTF-8 and may hold a syntax error of
            // their own, which comes first in reading order.
            let good = &bytes[..e.valid_up_to()];
            let line = 1 + good.iter().filter(|&&b| b == b'\n').count();
            let last_nl = good.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
            // `good[..last_nl]` ends at a line boundary, so it is whole valid lines.
            let head = std::str::from_utf8(&good[..last_nl]).unwrap_or("");
            let mut sink = Vec::new();
            parse_text(head, &mut sink)?;
            return Err(InputError::InvalidUtf8 { line });
        }
    };
    let mut points = Vec::with_capacity(text.len() / 16);
    parse_text(text, &mut points)?;
    Ok(points)
}

/// Parses valid UTF-8 text line by line into `out`.
fn parse_text(text: &str, out: &mut Vec<Point>) -> Result<(), InputError> {
    for (i, raw) in text.split('\n').enumerate() {
        let line = i + 1;
        let content = raw.strip_suffix('\r').unwrap_or(raw);
        if let Some(p) = parse_line(content, line)? {
            out.push(p);
        }
    }
    Ok(())
}

/// The 1-based physical line of the point with 0-based index `index` in an input that parses,
/// `None` if it has fewer points. Used to name the line of a point rejected after parsing.
pub fn line_of_point(bytes: &[u8], index: usize) -> Option<usize> {
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let text = std::str::from_utf8(bytes).ok()?;
    let mut seen = 0usize;
    for (i, raw) in text.split('\n').enumerate() {
        let content = raw.strip_suffix('\r').unwrap_or(raw);
        if let Ok(Some(_)) = parse_line(content, i + 1) {
            if seen == index {
                return Some(i + 1);
            }
            seen += 1;
        }
    }
    None
}

/// Whitespace between numbers: ASCII space, tab, vertical tab, form feed.
#[inline]
/// A blank of the contract: space, tab, vertical tab, form feed.
pub(crate) fn is_blank(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\x0B' | b'\x0C')
}

/// Skips the separator at `b[*i..]` (blanks and at most one comma, the contract's rule, also
/// used by the table reader of `formats`); `Ok(true)` at the end of the line.
///
/// # Errors
/// Two commas in a row, or a comma after the last field.
pub(crate) fn skip_separator(b: &[u8], i: &mut usize, line: usize) -> Result<bool, InputError> {
    let mut commas = 0usize;
    while *i < b.len() && (is_blank(b[*i]) || b[*i] == b',') {
        if b[*i] == b',' {
            commas += 1;
            if commas == 2 {
                return Err(InputError::EmptySeparator { line });
            }
        }
        *i += 1;
    }
    if *i == b.len() && commas > 0 {
        return Err(InputError::TrailingComma { line });
    }
    Ok(*i == b.len())
}

/// Parses one physical line (its line end removed): `Ok(None)` for a blank or comment line.
///
/// # Errors
/// The rule the line breaks, with `line` in the error.
pub fn parse_line(content: &str, line: usize) -> Result<Option<Point>, InputError> {
    // Everything from the first `#` on is a comment: `#` can be part of no number.
    let body = match content.find('#') {
        Some(k) => &content[..k],
        None => content,
    };
    let b = body.as_bytes();
    let mut tokens: [&str; 2] = ["", ""];
    let mut count = 0usize;
    let mut i = 0usize;
    // Skip leading blanks.
    while i < b.len() && is_blank(b[i]) {
        i += 1;
    }
    if i == b.len() {
        return Ok(None); // blank line, or a comment line
    }
    if b[i] == b',' {
        return Err(InputError::LeadingComma { line });
    }
    loop {
        // A token: everything up to a blank or comma.
        let start = i;
        while i < b.len() && !is_blank(b[i]) && b[i] != b',' {
            i += 1;
        }
        let token = &body[start..i];
        if count < 2 {
            tokens[count] = token;
        } else if count == 2 {
            // Check the first two tokens first: a bad number on a line with too many is
            // reported as the bad number it is.
            check_tokens(&tokens, line)?;
        }
        count += 1;
        // A separator: blanks, at most one comma, blanks.
        if skip_separator(b, &mut i, line)? {
            break;
        }
    }
    if count != 2 {
        if count < 2 {
            check_tokens(&tokens[..count], line)?;
        }
        return Err(InputError::WrongCount { line, found: count });
    }
    let x = parse_number(tokens[0], line)?;
    let y = parse_number(tokens[1], line)?;
    Ok(Some(Point::new(x, y)))
}

fn check_tokens(tokens: &[&str], line: usize) -> Result<(), InputError> {
    for t in tokens {
        parse_number(t, line)?;
    }
    Ok(())
}

/// Parses one number token of the contract's grammar to the nearest `f64`.
///
/// # Errors
/// [`InputError::NotFinite`] for `nan`/`inf`/`infinity` in any case and sign,
/// [`InputError::InvalidNumber`] for anything outside the grammar,
/// [`InputError::UnexpectedChar`] for a control or non-ASCII whitespace character,
/// [`InputError::Overflow`] for a value beyond `f64::MAX` after rounding.
pub fn parse_number(token: &str, line: usize) -> Result<f64, InputError> {
    if !is_decimal(token.as_bytes()) {
        let unsigned = token.strip_prefix(['+', '-']).unwrap_or(token);
        if ["nan", "inf", "infinity"]
            .iter()
            .any(|w| unsigned.eq_ignore_ascii_case(w))
        {
            return Err(InputError::NotFinite {
                line,
                token: token.to_string(),
            });
        }
        if let Some(ch) = token
            .chars()
            .find(|c| c.is_control() || c.is_whitespace() || *c == '\u{FEFF}')
        {
            return Err(InputError::UnexpectedChar { line, ch });
        }
        return Err(InputError::InvalidNumber {
            line,
            token: quote(token),
        });
    }
    match token.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(InputError::Overflow {
            line,
            token: quote(token),
        }),
        // Unreachable in practice: the grammar above is a subset of `from_str`'s.
        Err(_) => Err(InputError::InvalidNumber {
            line,
            token: quote(token),
        }),
    }
}

/// The contract's number grammar: `[+-]? (D+ ('.' D*)? | '.' D+) ([eE] [+-]? D+)?`.
fn is_decimal(s: &[u8]) -> bool {
    let mut i = 0;
    if i < s.len() && (s[i] == b'+' || s[i] == b'-') {
        i += 1;
    }
    let int_start = i;
    while i < s.len() && s[i].is_ascii_digit() {
        i += 1;
    }
    let int_digits = i - int_start;
    let mut frac_digits = 0;
    if i < s.len() && s[i] == b'.' {
        i += 1;
        let frac_start = i;
        while i < s.len() && s[i].is_ascii_digit() {
            i += 1;
        }
        frac_digits = i - frac_start;
    }
    if int_digits == 0 && frac_digits == 0 {
        return false;
    }
    if i < s.len() && (s[i] == b'e' || s[i] == b'E') {
        i += 1;
        if i < s.len() && (s[i] == b'+' || s[i] == b'-') {
            i += 1;
        }
        let exp_start = i;
        while i < s.len() && s[i].is_ascii_digit() {
            i += 1;
        }
        if i == exp_start {
            return false;
        }
    }
    i == s.len()
}

/// A token cut to [`QUOTE_LIMIT`] characters for a message.
fn quote(token: &str) -> String {
    if token.chars().count() <= QUOTE_LIMIT {
        token.to_string()
    } else {
        let cut: String = token.chars().take(QUOTE_LIMIT).collect();
        format!("{cut}...")
    }
}

/// Writes a point as a line of the input format that parses back to the identical `f64`s
/// (shortest round-trip form, Rust's `{:?}` for `f64`).
pub fn format_point(p: Point) -> String {
    format!("{:?} {:?}", p.x, p.y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn one(s: &str) -> Result<Point, InputError> {
        let v = parse_points(s.as_bytes())?;
        assert_eq!(v.len(), 1, "expected one point in {s:?}");
        Ok(v[0])
    }

    fn err(s: &[u8]) -> InputError {
        parse_points(s).expect_err("input should be rejected")
    }

    fn xy(p: Point) -> (f64, f64) {
        (p.x, p.y)
    }

    #[test]
    fn number_forms_of_the_contract() -> Result<(), InputError> {
        assert_eq!(xy(one("1 -2.5")?), (1.0, -2.5));
        assert_eq!(xy(one("+1 .5")?), (1.0, 0.5));
        assert_eq!(xy(one("5. 1e-3")?), (5.0, 1e-3));
        assert_eq!(xy(one("1E+300 -1e300")?), (1e300, -1e300));
        assert_eq!(xy(one("-.5 +.25e1")?), (-0.5, 2.5));
        assert_eq!(xy(one("0007 1.e2")?), (7.0, 100.0));
        Ok(())
    }

    #[test]
    fn rounding_to_nearest() -> Result<(), InputError> {
        // 0.1 is not a binary fraction: it rounds to the nearest f64.
        assert_eq!(one("0.1 0.2")?.x.to_bits(), 0.1f64.to_bits());
        // 2^53 + 1 is halfway between two f64s: ties to even gives 2^53.
        assert_eq!(one("9007199254740993 0")?.x, 9007199254740992.0);
        // Many digits still round correctly.
        let p = one("0.30000000000000000000000000000000000001 1")?;
        assert_eq!(p.x, 0.3);
        Ok(())
    }

    #[test]
    fn underflow_gives_zero_or_subnormal() -> Result<(), InputError> {
        assert_eq!(one("1e-400 0")?.x, 0.0);
        assert_eq!(one("-1e-400 0")?.x.to_bits(), (-0.0f64).to_bits());
        assert_eq!(one("5e-324 0")?.x, f64::from_bits(1));
        assert_eq!(one("1e-99999999999999999999 0")?.x, 0.0);
        Ok(())
    }

    #[test]
    fn overflow_is_an_error() {
        assert_eq!(
            err(b"1e999 0"),
            InputError::Overflow {
                line: 1,
                token: "1e999".into()
            }
        );
        assert!(matches!(
            err(b"0 0\n0 -1e309"),
            InputError::Overflow { line: 2, .. }
        ));
        assert!(matches!(
            err(b"0 1e99999999999999999999"),
            InputError::Overflow { line: 1, .. }
        ));
        // The largest finite value and a value just below the rounding threshold are fine.
        assert_eq!(one("1.7976931348623157e308 0").unwrap().x, f64::MAX);
        assert_eq!(one("1.7976931348623158e308 0").unwrap().x, f64::MAX);
    }

    #[test]
    fn nan_inf_infinity_in_any_case_rejected() {
        for t in [
            "nan",
            "NaN",
            "-nan",
            "+NAN",
            "inf",
            "-Inf",
            "+INF",
            "infinity",
            "-Infinity",
            "INFINITY",
        ] {
            let e = err(format!("1 {t}\n").as_bytes());
            assert_eq!(
                e,
                InputError::NotFinite {
                    line: 1,
                    token: t.into()
                },
                "{t}"
            );
            let e = err(format!("{t} 1\n").as_bytes());
            assert!(matches!(e, InputError::NotFinite { line: 1, .. }), "{t}");
        }
    }

    #[test]
    fn hex_underscore_and_other_forms_rejected() {
        for t in [
            "0x10",
            "0X1p3",
            "1_000",
            "1,000.5.5",
            "1e",
            "1e+",
            ".",
            "-",
            "+",
            "e5",
            ".e5",
            "--1",
            "+-1",
            "1e5.5",
            "1d5",
            "١",
            "1f",
            "1.0f64",
            "infinit",
            "snan",
            "1..2",
            "٣.٥",
            "0b101",
        ] {
            let s = format!("{t} 2\n");
            let e = err(s.as_bytes());
            assert!(
                matches!(
                    e,
                    InputError::InvalidNumber { line: 1, .. } | InputError::WrongCount { .. }
                ),
                "{t}: {e:?}"
            );
        }
    }

    #[test]
    fn separators_whitespace_and_one_comma() -> Result<(), InputError> {
        for s in [
            "1 2",
            "1,2",
            "1, 2",
            "1 ,2",
            "1 , 2",
            "1\t2",
            " \t1 \t , \t2 \t",
            "1\x0C2",
        ] {
            assert_eq!(xy(one(s)?), (1.0, 2.0), "{s:?}");
        }
        Ok(())
    }

    #[test]
    fn empty_leading_and_trailing_comma_rejected() {
        assert_eq!(err(b"1,,2"), InputError::EmptySeparator { line: 1 });
        assert_eq!(err(b"1, ,2"), InputError::EmptySeparator { line: 1 });
        assert_eq!(err(b"0 0\n,1 2"), InputError::LeadingComma { line: 2 });
        assert_eq!(err(b"  , 1 2"), InputError::LeadingComma { line: 1 });
        assert_eq!(err(b"1 2,"), InputError::TrailingComma { line: 1 });
        assert_eq!(
            err(b"1 2 , # comment"),
            InputError::TrailingComma { line: 1 }
        );
        assert_eq!(err(b","), InputError::LeadingComma { line: 1 });
    }

    #[test]
    fn fewer_or_more_than_two_numbers_rejected() {
        assert_eq!(err(b"1"), InputError::WrongCount { line: 1, found: 1 });
        assert_eq!(
            err(b"0 0\n\n1 2 3"),
            InputError::WrongCount { line: 3, found: 3 }
        );
        assert_eq!(err(b"1,2,3"), InputError::WrongCount { line: 1, found: 3 });
        assert_eq!(
            err(b"1 2 3 4 5"),
            InputError::WrongCount { line: 1, found: 5 }
        );
        // A bad number is named even on a line with the wrong count.
        assert!(matches!(
            err(b"x"),
            InputError::InvalidNumber { line: 1, .. }
        ));
        assert!(matches!(
            err(b"1 nan 3"),
            InputError::NotFinite { line: 1, .. }
        ));
    }

    #[test]
    fn line_ends_lf_and_crlf() -> Result<(), InputError> {
        let v = parse_points(b"0 0\r\n1 1\n2 2\r\n")?;
        assert_eq!(v.len(), 3);
        let v = parse_points(b"0 0\n1 1")?; // no final line end
        assert_eq!(v.len(), 2);
        // A lone CR is not a line end.
        let e = err(b"0 0\r1 1\n");
        assert_eq!(e, InputError::UnexpectedChar { line: 1, ch: '\r' });
        assert!(e.to_string().contains("lone carriage return"), "{e}");
        Ok(())
    }

    #[test]
    fn blank_and_comment_lines_skipped_and_counted() {
        let s = b"\n# header\n   \t\n  # indented comment\r\n\r\n0 0 # first\n1 1#tight\n2 x\n";
        assert_eq!(
            err(s),
            InputError::InvalidNumber {
                line: 8,
                token: "x".into()
            }
        );
        let v = parse_points(&s[..s.len() - 4]).expect("valid prefix");
        assert_eq!(
            v.iter().map(|p| xy(*p)).collect::<Vec<_>>(),
            vec![(0.0, 0.0), (1.0, 1.0)]
        );
    }

    #[test]
    fn comment_after_the_numbers() -> Result<(), InputError> {
        assert_eq!(xy(one("3 4 # a comment, with 1 2 3 numbers")?), (3.0, 4.0));
        assert_eq!(xy(one("3,4#")?), (3.0, 4.0));
        assert_eq!(err(b"3 # 4"), InputError::WrongCount { line: 1, found: 1 });
        Ok(())
    }

    #[test]
    fn byte_order_mark_skipped_at_start_only() -> Result<(), InputError> {
        assert_eq!(xy(one("\u{FEFF}1 2")?), (1.0, 2.0));
        assert_eq!(parse_points("\u{FEFF}# c\n1 2\n".as_bytes())?.len(), 1);
        let e = err("1 2\n\u{FEFF}3 4\n".as_bytes());
        assert_eq!(
            e,
            InputError::UnexpectedChar {
                line: 2,
                ch: '\u{FEFF}'
            }
        );
        Ok(())
    }

    #[test]
    fn invalid_utf8_names_the_line() {
        assert_eq!(
            err(b"0 0\n1 1\n\xFF 2\n"),
            InputError::InvalidUtf8 { line: 3 }
        );
        assert_eq!(err(b"0 0 # caf\xC3\n"), InputError::InvalidUtf8 { line: 1 });
        assert_eq!(err(b"# \xE2\x82\n0 0"), InputError::InvalidUtf8 { line: 1 });
        // A syntax error on an earlier line comes first.
        assert_eq!(
            err(b"0\n\xFF\n"),
            InputError::WrongCount { line: 1, found: 1 }
        );
        // Valid UTF-8 comments are fine.
        assert_eq!(
            parse_points("0 0 # café ∑\n".as_bytes()).map(|v| v.len()),
            Ok(1)
        );
    }

    #[test]
    fn non_ascii_whitespace_rejected() {
        // No-break space between the numbers.
        assert_eq!(
            err("1\u{A0}2".as_bytes()),
            InputError::UnexpectedChar {
                line: 1,
                ch: '\u{A0}'
            }
        );
        assert_eq!(
            err(b"1\x002"),
            InputError::UnexpectedChar { line: 1, ch: '\0' }
        );
    }

    #[test]
    fn no_points_is_an_error_where_required() {
        assert_eq!(err(b""), InputError::NoPoints);
        assert_eq!(err(b"\n# only comments\n\n"), InputError::NoPoints);
        assert_eq!(err(b"\xEF\xBB\xBF"), InputError::NoPoints);
        assert_eq!(parse_point_lines(b"# nothing\n"), Ok(vec![]));
    }

    #[test]
    fn negative_zero_kept() -> Result<(), InputError> {
        let p = one("-0 -0.0")?;
        assert!(p.x.is_sign_negative() && p.y.is_sign_negative());
        Ok(())
    }

    #[test]
    fn line_of_point_counts_physical_lines() {
        let s = "\u{FEFF}# c\n0 0\n\n1 1\r\n  # x\n2 2\n".as_bytes();
        assert_eq!(line_of_point(s, 0), Some(2));
        assert_eq!(line_of_point(s, 1), Some(4));
        assert_eq!(line_of_point(s, 2), Some(6));
        assert_eq!(line_of_point(s, 3), None);
    }

    #[test]
    fn messages_name_the_line() {
        let e = err(b"0 0\n# c\n\n1 0x5\n");
        assert_eq!(e.line(), Some(4));
        assert_eq!(e.to_string(), "line 4: `0x5` is not a decimal number");
        assert_eq!(InputError::NoPoints.line(), None);
        let long = format!("1 {}", "9".repeat(100) + "z");
        let msg = err(long.as_bytes()).to_string();
        assert!(
            msg.starts_with("line 1: `9999") && msg.contains("...` is not"),
            "{msg}"
        );
    }

    #[test]
    fn format_point_round_trips_extremes() -> Result<(), InputError> {
        for (x, y) in [
            (-0.0, 0.0),
            (f64::from_bits(1), -f64::MIN_POSITIVE),
            (1e300, f64::MAX),
            (0.1, 1.0 / 3.0),
            (123456789.0, -1e-7),
        ] {
            let p = one(&format_point(Point::new(x, y)))?;
            assert_eq!((p.x.to_bits(), p.y.to_bits()), (x.to_bits(), y.to_bits()));
        }
        Ok(())
    }

    fn finite_f64() -> impl Strategy<Value = f64> {
        prop_oneof![
            any::<f64>().prop_filter("finite", |v| v.is_finite()),
            (-1000i32..1000).prop_map(f64::from),
            (any::<u64>()).prop_map(|b| f64::from_bits(b & 0x800F_FFFF_FFFF_FFFF)), // subnormal
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig::default())]

        #[test]
        fn random_bytes_give_value_or_error(bytes in proptest::collection::vec(any::<u8>(), 0..200)) {
            let _ = parse_point_lines(&bytes);
        }

        #[test]
        fn random_text_of_format_characters_gives_value_or_error(
            s in "[0-9eE+\\-., \t#\r\nxna_]{0,80}"
        ) {
            if let Ok(pts) = parse_point_lines(s.as_bytes()) {
                prop_assert!(pts.iter().all(|p| p.is_finite()));
            }
        }

        #[test]
        fn printed_points_parse_back_identically(
            pts in proptest::collection::vec((finite_f64(), finite_f64()), 1..30),
            crlf in any::<bool>(),
            comma in any::<bool>(),
        ) {
            let end = if crlf { "\r\n" } else { "\n" };
            let text: String = pts
                .iter()
                .map(|&(x, y)| {
                    let line = format_point(Point::new(x, y));
                    let line = if comma { line.replacen(' ', ", ", 1) } else { line };
                    line + end
                })
                .collect();
            let back = parse_points(text.as_bytes()).map_err(|e| TestCaseError::fail(e.to_string()))?;
            prop_assert_eq!(back.len(), pts.len());
            for (p, &(x, y)) in back.iter().zip(&pts) {
                prop_assert_eq!((p.x.to_bits(), p.y.to_bits()), (x.to_bits(), y.to_bits()));
            }
        }
    }
}
