//! The crate's one error type (the checks that raise it are in `prepare`).

/// Why a point set cannot be triangulated.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum TriangulationError {
    /// The point at input index `index` has a NaN or infinite coordinate.
    NonFinite {
        /// Input index of the first such point.
        index: usize,
    },
    /// The point at input index `index` lies outside the exact domain of
    /// `lune_predicates::domain` for [`MAX_DEGREE`](lune_predicates::domain::MAX_DEGREE) (degree 6, so that every
    /// lune predicate, not only the triangulation's degree-4 in-circle, is
    /// exact on the triangulation's points): a coordinate of magnitude
    /// `2^163` or more, or one with a set bit below `2^-179`. No rescaling is
    /// attempted.
    OutOfDomain {
        /// Input index of the first such point.
        index: usize,
    },
    /// More points than vertex labels (`u32`) can address.
    TooManyPoints {
        /// Number of points given.
        count: usize,
        /// The largest number accepted, [`MAX_POINTS`](crate::MAX_POINTS).
        max: usize,
    },
    /// The requested operation is not available in this build.
    Unsupported(&'static str),
}

impl core::fmt::Display for TriangulationError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            TriangulationError::NonFinite { index } => {
                write!(f, "point {index} has a non-finite coordinate (NaN or infinity)")
            }
            TriangulationError::OutOfDomain { index } => write!(
                f,
                "point {index} has a coordinate outside the exact domain (|x| < 2^163, no set bit below 2^-179)"
            ),
            TriangulationError::TooManyPoints { count, max } => {
                write!(f, "{count} points given, at most {max} supported")
            }
            TriangulationError::Unsupported(what) => write!(f, "unsupported: {what}"),
        }
    }
}

impl std::error::Error for TriangulationError {}
