//! Decoders, properties and Rust-test printers for lune's fuzz targets.
//!
//! Each module is one target: `decode` turns libFuzzer's bytes into a case
//! (never failing, so every byte string is an input), `check` runs the
//! target's property against the exact oracles of `lune-oracle` and returns
//! `Err` with a description on any disagreement. The case types implement
//! `arbitrary::Arbitrary` (through `decode`) and print, as their `Debug`, a
//! `#[test]` function ready to paste into the `tests/fuzz_regressions.rs` of
//! the crate concerned (`cargo fuzz fmt <target> <artifact>` prints it).
//!
//! | target | module | checks |
//! |---|---|---|
//! | `predicates` | [`predicates`] | every predicate and its stages vs the exact-rational oracle; `domain::Scale` |
//! | `triangulate` | [`triangulate`] | `check()`, empty circles, hull, perturbed brute force, D&C = Bowyer–Watson |
//! | `graphs` | [`graphs`] | every graph vs its brute-force definition |
//! | `parse` | [`parse`] | the CLI point parser: value or clean error; round trip |
//! | `large` | [`large`] | up to 4096 points: the triangulation by its definition (local Delaunay), Gabriel, RNG, Urquhart, NNG, EMST by O(n²) definitions |
//! | `readers` | [`readers`] | every reader of `lune_io::formats` on well-formed files, damaged or not: read back bit for bit, errors placed |
//! | `prepare` | [`prepare`] | the preparation path (`InputScale`): scaling by `2^k` changes no predicate, triangulation or method |
//! | `reconstruct` | [`reconstruct`] | CR, CRWN, `curve`, `curve-noisy`: no refusal of valid input, CR = its definition, output invariants |
//!
//! Every target that triangulates also runs the divide and conquer on two
//! threads, at the default windows and at windows forced down to 16 points,
//! and requires the one-thread arrays ([`threads`]).
//!
//! The library builds on stable: `cargo test` in `fuzz/` replays the
//! committed corpora through the same properties (`tests/corpus.rs`).
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod bytes;
pub mod graphs;
pub mod large;
pub mod parse;
pub mod predicates;
pub mod prepare;
pub mod print;
pub mod readers;
pub mod reconstruct;
pub mod threads;
pub mod triangulate;

/// Run a target's property on raw bytes by name (`predicates`,
/// `triangulate`, `graphs`, `parse`, `reconstruct`, `large`, `readers`, `prepare`); `None`
/// for an unknown name.
pub fn check_bytes(target: &str, data: &[u8]) -> Option<Result<(), String>> {
    Some(match target {
        "predicates" => predicates::check(&predicates::PredicateCase::decode(data)),
        "triangulate" => triangulate::check(&triangulate::TriangulateCase::decode(data)),
        "graphs" => graphs::check(&graphs::GraphsCase::decode(data)),
        "parse" => parse::check(&parse::ParseCase {
            bytes: data.to_vec(),
        }),
        "reconstruct" => reconstruct::check(&reconstruct::ReconstructCase::decode(data)),
        "large" => large::check(&large::LargeCase::decode(data)),
        "readers" => readers::check(&readers::ReadersCase::decode(data)),
        "prepare" => prepare::check(&prepare::PrepareCase::decode(data)),
        _ => return None,
    })
}

/// The names of the targets.
pub const TARGETS: [&str; 8] = [
    "predicates",
    "triangulate",
    "graphs",
    "parse",
    "reconstruct",
    "large",
    "readers",
    "prepare",
];
