//! Fuzz target `reconstruct`: see `lune_fuzz_kit::reconstruct` for the inputs and the property.
#![no_main]

use libfuzzer_sys::fuzz_target;
use lune_fuzz_kit::reconstruct::ReconstructCase;

fuzz_target!(|case: ReconstructCase| {
    if let Err(why) = lune_fuzz_kit::reconstruct::check(&case) {
        panic!("{why}\n\nRegression test (paste into the crate's tests/fuzz_regressions.rs):\n{case:?}");
    }
});
