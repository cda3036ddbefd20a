//! Inputs from the `parse` fuzz target (`fuzz/`), as named tests.
//!
//! Paste the `Debug` of a failing `ParseCase` (printed by the target and by
//! `cargo fuzz fmt parse <artifact>`) below; it calls [`check_parse`], the
//! target's property in short: the parser returns points or an error naming a
//! line that exists, never panics, and printed points parse back bit for bit.
//! The first tests are seeds of the fuzz corpus, kept as examples.

use lune_io::points::{format_point, parse_points};

/// The `parse` fuzz target's property on one input (see the module docs).
fn check_parse(bytes: &[u8]) {
    check_formats(bytes);
    let lines = 1 + bytes.iter().filter(|&&b| b == b'\n').count();
    match parse_points(bytes) {
        Ok(points) => {
            let text: String = points.iter().map(|&p| format_point(p) + "\n").collect();
            let back = parse_points(text.as_bytes()).expect("printed points parse");
            let bits = |v: &[lune_predicates::Point]| {
                v.iter()
                    .map(|p| (p.x.to_bits(), p.y.to_bits()))
                    .collect::<Vec<_>>()
            };
            assert_eq!(bits(&back), bits(&points), "round trip");
        }
        Err(e) => {
            assert!(!e.to_string().is_empty());
            if let Some(l) = e.line() {
                assert!((1..=lines).contains(&l), "{e} names line {l} of {lines}");
            }
        }
    }
}

/// Every reader of `lune_io::formats`, detected and forced, with and without chosen columns:
/// finite points, or an error whose line (or byte offset) lies inside the input.
fn check_formats(bytes: &[u8]) {
    use lune_io::formats::{read, Format, Location, Options};
    let lines = 1 + bytes.iter().filter(|&&b| b == b'\n' || b == b'\r').count();
    let mut forced = vec![None];
    forced.extend(Format::ALL.map(Some));
    for format in forced {
        for columns in [None, "1,2".parse().ok()] {
            let opts = Options {
                format,
                columns,
                name: None,
                allow_empty: true,
            };
            match read(bytes, &opts) {
                Ok(input) => assert!(input.points.iter().all(|p| p.is_finite())),
                Err(e) => {
                    assert!(!e.to_string().is_empty());
                    match e.location() {
                        Some(Location::Line(l)) => assert!((1..=lines).contains(&l), "{e}"),
                        Some(Location::Byte(b)) => assert!(b <= bytes.len(), "{e}"),
                        None => {}
                    }
                }
            }
        }
    }
}

/// Seed `corpus/parse/binary-le.ply` cut short: the byte offset of the cut row.
#[test]
fn seed_binary_ply_cut_short() {
    let pts = [
        lune_predicates::Point::new(0.0, 0.0),
        lune_predicates::Point::new(1.0, 0.5),
    ];
    let bin = lune_io::ply::write_binary(&pts, &[(0, 1)]);
    for cut in 0..bin.len() {
        check_parse(&bin[..cut]);
    }
}

/// Seed `corpus/parse/bom-crlf.txt`: a byte-order mark, a tab, CRLF, then a hexadecimal number.
#[test]
fn seed_bom_crlf_then_hexadecimal() {
    check_parse(b"\xef\xbb\xbf0.1\t0.2\r\n0x10 3\r\n");
    assert_eq!(
        parse_points(b"\xef\xbb\xbf0.1\t0.2\r\n0x10 3\r\n")
            .unwrap_err()
            .line(),
        Some(2)
    );
}

/// Seed `corpus/parse/forms.txt`: every accepted number form, subnormal and `f64::MAX` included.
#[test]
fn seed_number_forms_round_trip() {
    check_parse(b"+1 -2.5\n.5 5.\n1e-3 1E+300\n-0 0\n4.9e-324 1.7976931348623157e308\n");
    assert_eq!(parse_points(b"4.9e-324 -0\n").unwrap()[0].x.to_bits(), 1);
}

/// Found by `cargo fuzz` (see fuzz/README.md): a lone `\r` inside a comment line made the
/// file look like one with bare `\r` line ends, and detection read `4 1` as a point the
/// contract's parser (rightly) skips as part of the comment.
#[test]
fn fuzz_parse_b10e2f8d() {
    check_parse(b"#\r4  1 # corer\n\n0, 1\n");
    let bytes = b"#\r4  1 # corer\n\n0, 1\n";
    let read = lune_io::formats::read(bytes, &Default::default()).expect("a contract file");
    assert_eq!(read.points, parse_points(bytes).expect("contract"));
}
