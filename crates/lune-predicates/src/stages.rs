//! The two stages of every derived predicate, for benches, fuzzers and filter studies.
//!
//! Each predicate of this crate (other than `orient2d` and `in_circle`, which
//! `robust` runs adaptively) is `filter(...).unwrap_or_else(|| exact(...))`.
//! The `*_filter` functions return the sign of the predicate's polynomial
//! when the floating-point evaluation is certified by the error bound, and
//! `None` otherwise; the `*_exact` functions always evaluate the polynomial in
//! expansion arithmetic. Both are exact when they answer, inside
//! [`crate::domain`]. Use them to measure the cost of each stage and how often
//! the filter fails; use the predicates themselves everywhere else.
//!
//! | stage pair | polynomial (sign taken) | degree | filter bound |
//! |---|---|---|---|
//! | `lengths_*(a, b, c, d)` | `\|a-b\|² - \|c-d\|²` | 2 | `(4 + 48ε)ε` |
//! | `distance_to_*(c, r, x)` | `\|x-c\|² - r²` | 2 | `(4 + 48ε)ε` |
//! | `dot_*(o, a, b)` | `(a-o)·(b-o)` | 2 | `(3 + 30ε)ε` |
//! | `beta_lune_*(p, q, r, β)` | `\|r-p\|² - β (r-p)·(q-p)` | 2 (+β) | `(5 + 70ε)ε` |
//! | `beta_circle_*(p, q, r, β)` | `β²D² - (β-1)(β+1)\|p-r\|²\|q-r\|²` | 4 (+β²) | `(13 + 390ε)ε` |
//! | `circumradius_*(a, b, c, p, q)` | `\|ab\|²\|bc\|²\|ca\|² - 4O²\|pq\|²` | 6 | `(14 + 448ε)ε` |

pub use crate::basic::{
    in_circle_error_free, in_circle_filter, in_circle_integer_stage as in_circle_integer,
    orient2d_error_free,
};
pub use crate::circumradius::{circumradius_error_free, circumradius_exact, circumradius_filter};
pub use crate::disk::{
    beta_circle_error_free, beta_circle_exact, beta_circle_filter, beta_lune_error_free,
    beta_lune_exact, beta_lune_filter, dot_error_free, dot_exact, dot_filter, dot_integer,
};
pub use crate::distance::{
    distance_to_error_free, distance_to_exact, distance_to_filter, lengths_error_free,
    lengths_exact, lengths_filter, lengths_integer,
};
