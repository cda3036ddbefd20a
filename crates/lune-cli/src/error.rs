//! The CLI's error type and its exit statuses.
//!
//! | status | meaning |
//! |---|---|
//! | 0 | success (also when the reader of standard output closed it early: `lune ... | head`) |
//! | 1 | the output could not be written (disk full, ...) |
//! | 2 | bad input or a usage error (unknown command or kind, bad option, missing file) |

use std::fmt;
use std::io;

use lune_io::formats::FormatError;
use lune_io::points::{InputError, ReadError};

/// Exit status of a usage error or bad input.
pub const EXIT_BAD_INPUT: i32 = 2;
/// Exit status when writing the output failed.
pub const EXIT_OUTPUT: i32 = 1;

/// Everything that stops a command. Each maps to an exit status ([`CliError::exit_status`]).
#[derive(Debug)]
pub enum CliError {
    /// A usage error found after argument parsing (a bad graph kind, a bad option value).
    Usage(String),
    /// The input could not be read (a missing file is a usage error: exit 2).
    Read(ReadError),
    /// The input does not follow the format.
    Input(InputError),
    /// The input does not follow its format (any of `lune_io::formats`).
    Format(FormatError),
    /// The points parse but cannot be processed (out of the exact domain, too many, ...).
    /// `line` is the 1-based physical line of the point at fault, when one is.
    Points {
        /// What is wrong.
        message: String,
        /// The 1-based physical line of the point at fault.
        line: Option<usize>,
    },
    /// Writing the output failed. A closed pipe is not reported (see [`CliError::is_broken_pipe`]).
    Output(io::Error),
}

impl CliError {
    /// The process exit status for this error.
    pub fn exit_status(&self) -> i32 {
        match self {
            CliError::Usage(_)
            | CliError::Read(_)
            | CliError::Input(_)
            | CliError::Format(_)
            | CliError::Points { .. } => EXIT_BAD_INPUT,
            CliError::Output(e) if e.kind() == io::ErrorKind::BrokenPipe => 0,
            CliError::Output(_) => EXIT_OUTPUT,
        }
    }

    /// The reader of standard output went away (`EPIPE`): exit quietly.
    pub fn is_broken_pipe(&self) -> bool {
        matches!(self, CliError::Output(e) if e.kind() == io::ErrorKind::BrokenPipe)
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Usage(m) => write!(f, "{m}"),
            CliError::Read(e) => write!(f, "{e}"),
            CliError::Input(e) => write!(f, "bad input: {e}"),
            CliError::Format(e) => write!(f, "bad input: {e}"),
            CliError::Points {
                message,
                line: Some(l),
            } => write!(f, "line {l}: {message}"),
            CliError::Points {
                message,
                line: None,
            } => write!(f, "{message}"),
            CliError::Output(e) => write!(f, "cannot write the output: {e}"),
        }
    }
}

impl std::error::Error for CliError {}

impl From<InputError> for CliError {
    fn from(e: InputError) -> Self {
        CliError::Input(e)
    }
}

impl From<FormatError> for CliError {
    fn from(e: FormatError) -> Self {
        CliError::Format(e)
    }
}

impl From<ReadError> for CliError {
    fn from(e: ReadError) -> Self {
        CliError::Read(e)
    }
}

impl From<io::Error> for CliError {
    fn from(e: io::Error) -> Self {
        CliError::Output(e)
    }
}
