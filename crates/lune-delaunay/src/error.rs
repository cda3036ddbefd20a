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
    /// The point at input index `index`, inserted into an existing
    /// triangulation ([`Triangulation::insert`](crate::Triangulation::insert)),
    /// cannot be carried exactly into its internal units: the triangulation
    /// was rescaled by `2^k ≠ 1` ([`InputScale`](crate::InputScale)) and the
    /// point times `2^k` would underflow (lose low bits) or overflow. Never
    /// raised at the identity scale, the scale of every set that lies in the
    /// predicates' fast domain or spans more than any power of two fits; the
    /// predicates are exact wherever the scaled point lies. A whole point set
    /// given to [`triangulate`](crate::triangulate) is never refused.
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
                write!(
                    f,
                    "point {index} has a non-finite coordinate (NaN or infinity)"
                )
            }
            TriangulationError::OutOfDomain { index } => write!(
                f,
                "point {index} cannot be represented exactly at the triangulation's scale \
                 (its coordinates times the scale's power of two underflow or overflow)"
            ),
            TriangulationError::TooManyPoints { count, max } => {
                write!(f, "{count} points given, at most {max} supported")
            }
            TriangulationError::Unsupported(what) => write!(f, "unsupported: {what}"),
        }
    }
}

impl std::error::Error for TriangulationError {}
