//! lune's file formats, shared by every front end (the CLI, `lune serve`, the
//! experiment runner, the fuzz kit): one reader or writer per format.
//!
//! | module | format | direction |
//! |---|---|---|
//! | [`formats`] | every point format behind one entry point ([`formats::read`]): text tables (CSV/TSV, headers, chosen columns, bare `\r`), PLY, Triangle's `.node`, GeoJSON; detection by content | read (Triangle's `.node`/`.ele`/`.poly`: write) |
//! | [`points`] | the contract's point files (`x y` per line) | read |
//! | [`ply`] | PLY curve samples (ASCII, binary little-endian): vertices and optional ground-truth edges | read, write |
//! | [`json`] | the contract's JSON (`points`, `triangles`, `edges`), `i j` edge lists, the `--stats` line | write |
//! | [`svg`] | SVG figures: points, edges, triangles, polygons, circles, captions | write |
//!
//! Nothing here decides geometry: readers produce [`Point`](lune_predicates::Point)s
//! and index pairs, writers print them. Every reader names the 1-based line (in a binary
//! PLY body, the byte offset) of the first fault and never panics, whatever the bytes.
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![deny(rustdoc::broken_intra_doc_links)]

pub mod formats;
pub mod json;
pub mod ply;
pub mod points;
pub mod svg;
