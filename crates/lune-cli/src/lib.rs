//! The `lune` command line, as a library: the shared pipeline ([`pipeline`]) and the commands
//! ([`triangulate`], [`graph`], ...). The file formats are `lune-io`'s. The binary
//! (`src/main.rs`) only holds the argument grammar.
//!
//! The behaviour is fixed by `docs/cli-contract.md`; `docs/cli.md` documents it for users.
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![deny(rustdoc::broken_intra_doc_links)]

pub mod compare;
pub mod demo;
pub mod error;
pub mod eval;
pub mod experiment;
pub mod graph;
pub mod pipeline;
pub mod sample;
pub mod serve;
pub mod triangulate;
