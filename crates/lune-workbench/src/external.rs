//! An external command as a method of the experiment, so that a published implementation
//! can run beside lune's on the same instances.
//!
//! # Protocol
//! - **In**: the input points as `x y` lines (shortest round-trip decimal) on the command's
//!   standard input, and the same text in a file whose path is in the environment variable
//!   `LUNE_POINTS` (for programs that want a file name). The command runs under `sh -c`.
//! - **Out**, on standard output: either only `i j` lines (0-based indices of input points:
//!   the edges, on the input points), or a first line `points N`, then `N` lines `x y` (new
//!   points), then `i j` lines indexing the new points. Blank lines and lines starting with
//!   `#` are skipped.
//! - **Failure**: a non-zero exit status, no exit within the timeout (the command's process
//!   group is killed), an unreadable output line, an index out of range or a loop `i i`. The
//!   experiment reports a failure as a failed row with the reason
//!   ([`Row::failure`](crate::experiment::Row::failure)); it never stops the run.
//!
//! The `x y` lines are written and read by `lune-io`'s point-line functions (the input
//! contract's grammar, shortest round-trip form); nothing is decided by floating point here.

use std::io::{Read, Write};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

use lune_predicates::Point;

use crate::sample::Edge;

/// An external command as a method.
#[derive(Clone, Debug, PartialEq)]
pub struct External {
    /// Its name in the tables and the CSV.
    pub name: String,
    /// The command line (run by `sh -c`).
    pub command: String,
    /// How long one run may take.
    pub timeout: Duration,
}

/// What an external command gave.
#[derive(Clone, Debug, PartialEq)]
pub struct ExternalOutput {
    /// New points, when the command printed a `points N` block.
    pub points: Option<Vec<Point>>,
    /// The edges (indices into the input points, or into the new points).
    pub edges: Vec<Edge>,
}

/// How many characters of the command's standard error a failure message quotes.
const STDERR_QUOTE: usize = 200;

impl External {
    /// `NAME=COMMAND` with a timeout.
    ///
    /// # Errors
    /// No `=`, an empty name or command, or a name with a comma or a space (names are CSV
    /// fields and `--algos` items).
    pub fn parse(spec: &str, timeout: Duration) -> Result<External, String> {
        let (name, command) = spec
            .split_once('=')
            .ok_or_else(|| format!("`{spec}`: expected NAME=COMMAND"))?;
        let name = name.trim();
        if name.is_empty() || name.contains([',', ' ', '\t']) {
            return Err(format!(
                "`{spec}`: the name must be non-empty, without commas or spaces"
            ));
        }
        if command.trim().is_empty() {
            return Err(format!("`{spec}`: empty command"));
        }
        Ok(External {
            name: name.to_string(),
            command: command.to_string(),
            timeout,
        })
    }

    /// Runs the command on the points.
    ///
    /// # Errors
    /// The command's failure, as a message (see the module docs).
    pub fn run(&self, pts: &[Point]) -> Result<ExternalOutput, String> {
        static COUNTER: AtomicU64 = AtomicU64::new(0);
        let mut input = String::with_capacity(pts.len() * 40);
        for &p in pts {
            input.push_str(&lune_io::points::format_point(p));
            input.push('\n');
        }
        let path = std::env::temp_dir().join(format!(
            "lune-external-{}-{}.xy",
            std::process::id(),
            COUNTER.fetch_add(1, Ordering::Relaxed)
        ));
        std::fs::write(&path, &input)
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        let result = self.run_with(&path, input);
        let _ = std::fs::remove_file(&path);
        let text = result?;
        parse_output(&text, pts.len())
    }

    fn run_with(&self, path: &std::path::Path, input: String) -> Result<String, String> {
        let mut cmd = Command::new("sh");
        cmd.arg("-c")
            .arg(&self.command)
            .env("LUNE_POINTS", path)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped());
        #[cfg(unix)]
        {
            use std::os::unix::process::CommandExt as _;
            cmd.process_group(0);
        }
        let mut child = cmd
            .spawn()
            .map_err(|e| format!("cannot start `sh -c {}`: {e}", self.command))?;
        let mut stdin = child.stdin.take();
        let writer = std::thread::spawn(move || {
            if let Some(s) = stdin.as_mut() {
                // A command that does not read its input closes the pipe: not an error.
                let _ = s.write_all(input.as_bytes());
            }
        });
        let mut out = child.stdout.take();
        let reader = std::thread::spawn(move || {
            let mut b = Vec::new();
            if let Some(o) = out.as_mut() {
                let _ = o.read_to_end(&mut b);
            }
            b
        });
        let mut err = child.stderr.take();
        let err_reader = std::thread::spawn(move || {
            let mut b = Vec::new();
            if let Some(o) = err.as_mut() {
                let _ = o.read_to_end(&mut b);
            }
            b
        });
        let start = Instant::now();
        let status = loop {
            match child.try_wait() {
                Ok(Some(st)) => break Ok(st),
                Ok(None) if start.elapsed() >= self.timeout => {
                    kill_group(&mut child);
                    let _ = child.wait();
                    break Err(format!(
                        "timed out after {:.1} s",
                        self.timeout.as_secs_f64()
                    ));
                }
                Ok(None) => std::thread::sleep(Duration::from_millis(2)),
                Err(e) => {
                    kill_group(&mut child);
                    let _ = child.wait();
                    break Err(format!("cannot wait for the command: {e}"));
                }
            }
        };
        let _ = writer.join();
        let stdout = reader.join().unwrap_or_default();
        let stderr = err_reader.join().unwrap_or_default();
        let status = status?;
        if !status.success() {
            let e = String::from_utf8_lossy(&stderr);
            let e: String = e.trim().chars().take(STDERR_QUOTE).collect();
            return Err(match status.code() {
                Some(c) => format!("exit status {c}: {e}"),
                None => format!("killed by a signal: {e}"),
            });
        }
        String::from_utf8(stdout).map_err(|_| "output is not UTF-8".to_string())
    }
}

/// Kills the command's process group (its children too), then the command itself.
fn kill_group(child: &mut std::process::Child) {
    #[cfg(unix)]
    {
        let _ = Command::new("kill")
            .arg("-KILL")
            .arg("--")
            .arg(format!("-{}", child.id()))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status();
    }
    let _ = child.kill();
}

/// Reads a command's output (see the module docs) for `n` input points.
///
/// # Errors
/// The first bad line, by number.
pub fn parse_output(text: &str, n: usize) -> Result<ExternalOutput, String> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(k, l)| (k + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'))
        .peekable();
    let mut points = None;
    if let Some((k, l)) = lines.peek().copied() {
        if let Some(rest) = l.strip_prefix("points") {
            lines.next();
            let m: usize = rest
                .trim()
                .parse()
                .map_err(|_| format!("output line {k}: `{l}`: expected `points N`"))?;
            let mut p = Vec::with_capacity(m.min(1 << 24));
            for _ in 0..m {
                let (k, l) = lines
                    .next()
                    .ok_or_else(|| format!("output: {m} points announced, {} given", p.len()))?;
                match lune_io::points::parse_line(l, k) {
                    Ok(Some(q)) => p.push(q),
                    Ok(None) => return Err(format!("output line {k}: `{l}`: expected `x y`")),
                    Err(e) => return Err(format!("output line {k}: `{l}`: expected `x y`: {e}")),
                }
            }
            points = Some(p);
        }
    }
    let bound = points.as_ref().map_or(n, Vec::len);
    let mut edges = Vec::new();
    for (k, l) in lines {
        let mut f = l.split_whitespace().map(str::parse::<usize>);
        match (f.next(), f.next(), f.next()) {
            (Some(Ok(i)), Some(Ok(j)), None) => {
                if i >= bound || j >= bound {
                    return Err(format!(
                        "output line {k}: `{l}`: index out of range (0..{bound})"
                    ));
                }
                if i == j {
                    return Err(format!("output line {k}: `{l}`: a loop"));
                }
                edges.push((i.min(j), i.max(j)));
            }
            _ => return Err(format!("output line {k}: `{l}`: expected `i j`")),
        }
    }
    edges.sort_unstable();
    edges.dedup();
    Ok(ExternalOutput { points, edges })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ext(cmd: &str, ms: u64) -> External {
        External::parse(&format!("x={cmd}"), Duration::from_millis(ms)).unwrap()
    }

    fn square() -> Vec<Point> {
        vec![
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(0.0, 1.0),
        ]
    }

    #[test]
    fn names_and_commands_parse() {
        let t = Duration::from_secs(1);
        let e = External::parse("nng=lune graph nng", t).unwrap();
        assert_eq!(
            (e.name.as_str(), e.command.as_str()),
            ("nng", "lune graph nng")
        );
        // `=` inside the command is kept.
        assert_eq!(External::parse("a=x=1 sh", t).unwrap().command, "x=1 sh");
        for bad in ["noequals", "=cmd", "a b=cmd", "a,b=cmd", "a=  "] {
            assert!(External::parse(bad, t).is_err(), "{bad}");
        }
    }

    #[test]
    fn output_forms_and_errors() {
        let o = parse_output("# comment\n0 1\n\n2 1\n1 0\n", 3).unwrap();
        assert_eq!(
            o,
            ExternalOutput {
                points: None,
                edges: vec![(0, 1), (1, 2)]
            }
        );
        let o = parse_output("points 2\n0.5 1\n-1 2e3\n0 1\n", 9).unwrap();
        assert_eq!(
            o.points.unwrap(),
            vec![Point::new(0.5, 1.0), Point::new(-1.0, 2000.0)]
        );
        assert_eq!(o.edges, vec![(0, 1)]);
        for (bad, what) in [
            ("0 3\n", "out of range"),
            ("1 1\n", "loop"),
            ("0 x\n", "expected `i j`"),
            ("0 1 2\n", "expected `i j`"),
            ("points 2\n0 0\n", "announced"),
            ("points 1\n0 nan\n", "expected `x y`"),
            ("points two\n", "points N"),
        ] {
            let e = parse_output(bad, 3).unwrap_err();
            assert!(e.contains(what), "{bad}: {e}");
        }
    }

    #[test]
    fn a_command_reads_stdin_or_the_file() {
        // Edges of the square's cycle, computed by awk from stdin ...
        let cycle = "awk '{n++} END {for (i = 0; i < n; i++) print i, (i + 1) % n}'";
        let o = ext(cycle, 20_000).run(&square()).unwrap();
        assert_eq!(o.edges, vec![(0, 1), (0, 3), (1, 2), (2, 3)]);
        // ... and from the file.
        let o = ext(&format!("{cycle} \"$LUNE_POINTS\" </dev/null"), 20_000)
            .run(&square())
            .unwrap();
        assert_eq!(o.edges.len(), 4);
        // New points: the input echoed back as a `points` block.
        let o = ext(
            "n=$(wc -l < \"$LUNE_POINTS\"); echo points $n; cat \"$LUNE_POINTS\"; echo 0 1",
            20_000,
        )
        .run(&square())
        .unwrap();
        assert_eq!(o.points.unwrap(), square());
    }

    #[test]
    fn failures_are_errors_not_panics() {
        let e = ext("echo oops >&2; exit 3", 20_000)
            .run(&square())
            .unwrap_err();
        assert!(e.contains("exit status 3") && e.contains("oops"), "{e}");
        let start = Instant::now();
        let e = ext("sleep 30", 300).run(&square()).unwrap_err();
        assert!(e.contains("timed out"), "{e}");
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "the group was killed"
        );
        let e = ext("echo 0 9", 20_000).run(&square()).unwrap_err();
        assert!(e.contains("out of range"), "{e}");
        let e = ext("/nonexistent/program", 20_000)
            .run(&square())
            .unwrap_err();
        assert!(e.contains("exit status 127"), "{e}");
    }
}
