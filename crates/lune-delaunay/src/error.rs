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
    /// does not fit its [`InputScale`](crate::InputScale): once scaled, it
    /// would lie outside the exact domain of `lune_predicates::domain` for
    /// [`MAX_DEGREE`](lune_predicates::domain::MAX_DEGREE) (degree 6, so that
    /// every lune predicate, not only the triangulation's degree-4 in-circle,
    /// is exact on the triangulation's points): a coordinate of magnitude
    /// `2^163` or more, or one with a set bit below `2^-179`, in internal
    /// units. A whole point set given to [`triangulate`](crate::triangulate)
    /// is rescaled instead.
    OutOfDomain {
        /// Input index of the first such point.
        index: usize,
    },
    /// The coordinates span more binary orders of magnitude than the exact
    /// domain holds, so no power-of-two rescaling brings them all inside:
    /// every coordinate is a multiple of `2^lowest_bit` and below
    /// `2^magnitude` in magnitude, and `magnitude - lowest_bit` exceeds
    /// `allowed_span` (342 for degree 6). E.g. `1e-200` and `1e200` together.
    DynamicRange {
        /// `G`: the smallest exponent of a lowest set bit over the coordinates.
        lowest_bit: i32,
        /// `H`: every coordinate is below `2^H` in magnitude.
        magnitude: i32,
        /// The largest span `H - G` the domain allows.
        allowed_span: i32,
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
                "point {index} has a coordinate outside the exact domain at the triangulation's \
                 scale (|x| < 2^163, no set bit below 2^-179)"
            ),
            TriangulationError::DynamicRange {
                lowest_bit,
                magnitude,
                allowed_span,
            } => write!(
                f,
                "the coordinates span too many binary orders of magnitude for exact predicates: \
                 finest bit 2^{lowest_bit}, magnitude below 2^{magnitude}, a span of {} where \
                 the exact domain allows {allowed_span} (no exact power-of-two rescaling fits)",
                magnitude - lowest_bit
            ),
            TriangulationError::TooManyPoints { count, max } => {
                write!(f, "{count} points given, at most {max} supported")
            }
            TriangulationError::Unsupported(what) => write!(f, "unsupported: {what}"),
        }
    }
}

impl std::error::Error for TriangulationError {}
