//! The HTTP/1.1 side of `lune serve`: reading one request from a connection
//! under deadlines and limits, and writing one answer.
//!
//! Why not `tiny_http` (which served the page before): it has no read or
//! write timeout per connection, no limit on a header line, and it hands a
//! request to a worker as soon as its head arrived, so two clients that send
//! a `Content-Length` and then stall held both workers for ever, and four
//! unfinished 64 MiB header lines took hundreds of megabytes. The server
//! needs very little of HTTP (one request per connection, bodies of at most
//! [`MAX_BODY_BYTES`], loopback only), so this module
//! reads the request itself, with every limit checked **before** any work:
//!
//! | what | limit | answer |
//! |---|---|---|
//! | the whole request (head and body) | [`Timeouts::read`] from the first byte | 408 |
//! | request line and headers together | [`MAX_HEAD_BYTES`] | 431 |
//! | header count | [`MAX_HEADERS`] | 431 |
//! | body | `MAX_BODY_BYTES`, from `Content-Length` before reading, or while reading a chunked body | 413 |
//! | `Content-Length` headers that disagree, or with `Transfer-Encoding` | | 400 |
//! | a `Transfer-Encoding` other than `chunked` | | 501 |
//! | writing the answer | [`Timeouts::write`] | connection closed |
//!
//! Every answer carries `Connection: close`: one request per connection, so a
//! connection's thread is free as soon as its answer is written.

use std::io::{self, Read, Write};
use std::net::{Shutdown, TcpStream};
use std::time::{Duration, Instant};

use super::api::{ApiError, MAX_BODY_BYTES};

/// Largest request head (request line and every header, with their line
/// ends), in bytes.
pub const MAX_HEAD_BYTES: usize = 16 << 10;
/// Largest number of header lines in a request.
pub const MAX_HEADERS: usize = 100;

/// The deadlines of one connection.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Timeouts {
    /// The whole request, head and body, must arrive within this time of the
    /// connection's start (a client that stalls gets 408 and is closed).
    pub read: Duration,
    /// Writing the answer must finish within this time.
    pub write: Duration,
}

impl Default for Timeouts {
    fn default() -> Self {
        Timeouts {
            read: Duration::from_secs(10),
            write: Duration::from_secs(30),
        }
    }
}

/// One complete request: its head parsed, its body read in full.
#[derive(Debug)]
pub(crate) struct Request {
    /// `GET`, `POST`, ... as sent.
    pub method: String,
    /// The request target (path and query).
    pub target: String,
    /// Every header as sent (names as sent; compare without case).
    pub headers: Vec<(String, String)>,
    /// The body (de-chunked).
    pub body: Vec<u8>,
}

impl Request {
    /// The values of every header named `name` (any case).
    pub fn all<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a str> + 'a {
        self.headers
            .iter()
            .filter(move |(n, _)| n.eq_ignore_ascii_case(name))
            .map(|(_, v)| v.as_str())
    }
}

/// What reading a connection gave.
pub(crate) enum Incoming {
    /// A complete request within every limit.
    Request(Request),
    /// A request refused before any work (answer this, then close).
    Refused(ApiError),
    /// The client closed the connection or sent nothing before the deadline:
    /// nobody to answer.
    Gone,
}

/// A connection with its read buffer and its deadline.
struct Conn<'a> {
    stream: &'a mut TcpStream,
    buf: Vec<u8>,
    deadline: Instant,
    /// Some byte of the request arrived (a timeout is then answered, 408).
    started: bool,
}

/// A read that did not give bytes.
enum Stop {
    /// The deadline passed.
    Timeout,
    /// The client closed the connection (or it broke).
    Closed,
}

impl Conn<'_> {
    /// Reads more bytes into `buf` (at most `max` more); waits at most until
    /// the deadline.
    fn fill(&mut self, max: usize) -> Result<usize, Stop> {
        let now = Instant::now();
        let left = self.deadline.saturating_duration_since(now);
        if left.is_zero() {
            return Err(Stop::Timeout);
        }
        self.stream
            .set_read_timeout(Some(left))
            .map_err(|_| Stop::Closed)?;
        let mut chunk = [0u8; 16 << 10];
        let want = max.clamp(1, chunk.len());
        loop {
            match self.stream.read(&mut chunk[..want]) {
                Ok(0) => return Err(Stop::Closed),
                Ok(k) => {
                    self.started = true;
                    self.buf.extend_from_slice(&chunk[..k]);
                    return Ok(k);
                }
                Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                Err(e)
                    if matches!(
                        e.kind(),
                        io::ErrorKind::WouldBlock | io::ErrorKind::TimedOut
                    ) =>
                {
                    return Err(Stop::Timeout)
                }
                Err(_) => return Err(Stop::Closed),
            }
        }
    }

    /// Reads up to and including the next `\r\n` (or `\n`), at most `limit`
    /// bytes; returns the line without its end. Consumes from `buf`.
    fn line(&mut self, limit: usize, what: &str) -> Result<Vec<u8>, Failure> {
        let mut from = 0;
        loop {
            if let Some(k) = self.buf[from..].iter().position(|&b| b == b'\n') {
                let end = from + k;
                let mut line: Vec<u8> = self.buf.drain(..=end).collect();
                line.pop();
                if line.last() == Some(&b'\r') {
                    line.pop();
                }
                return Ok(line);
            }
            from = self.buf.len();
            if self.buf.len() > limit {
                return Err(Failure::Refuse(ApiError::bad(format!(
                    "{what} longer than {limit} bytes"
                ))));
            }
            self.fill(limit + 1 - self.buf.len())?;
        }
    }

    /// Reads exactly `n` more body bytes into `out`.
    fn exact(&mut self, n: usize, out: &mut Vec<u8>) -> Result<(), Failure> {
        let mut left = n;
        loop {
            let take = left.min(self.buf.len());
            out.extend(self.buf.drain(..take));
            left -= take;
            if left == 0 {
                return Ok(());
            }
            self.fill(left)?;
        }
    }
}

/// Why reading stopped.
enum Failure {
    Refuse(ApiError),
    Stop(Stop),
}

impl From<Stop> for Failure {
    fn from(s: Stop) -> Failure {
        Failure::Stop(s)
    }
}

fn timeout() -> ApiError {
    ApiError::new(
        408,
        "the request did not arrive in time; send the whole request at once".to_string(),
    )
}

/// Reads one request from `stream`, every limit checked as the bytes
/// arrive. `started` is when the connection was accepted (the read deadline
/// counts from it).
pub(crate) fn read_request(
    stream: &mut TcpStream,
    timeouts: Timeouts,
    started: Instant,
) -> Incoming {
    let mut conn = Conn {
        stream,
        buf: Vec::new(),
        deadline: started + timeouts.read,
        started: false,
    };
    match read_inner(&mut conn) {
        Ok(r) => Incoming::Request(r),
        Err(Failure::Refuse(e)) => Incoming::Refused(e),
        Err(Failure::Stop(Stop::Timeout)) if conn.started => Incoming::Refused(timeout()),
        Err(Failure::Stop(_)) => Incoming::Gone,
    }
}

fn read_inner(conn: &mut Conn<'_>) -> Result<Request, Failure> {
    let head_limit = MAX_HEAD_BYTES;
    let too_large = |what: &str| {
        Failure::Refuse(ApiError::new(
            431,
            format!("{what} exceeds the limit of {MAX_HEAD_BYTES} bytes for the request head"),
        ))
    };
    // The request line (empty lines before it are skipped, RFC 9112 2.2).
    let mut used = 0usize;
    let line = loop {
        let line = conn
            .line(head_limit - used, "the request line")
            .map_err(|f| match f {
                Failure::Refuse(_) => too_large("the request line"),
                other => other,
            })?;
        used += line.len() + 2;
        if !line.is_empty() {
            break line;
        }
        if used > head_limit {
            return Err(too_large("the request head"));
        }
    };
    let line = String::from_utf8(line)
        .map_err(|_| Failure::Refuse(ApiError::bad("the request line is not UTF-8")))?;
    let mut parts = line.split(' ');
    let (Some(method), Some(target), Some(version), None) =
        (parts.next(), parts.next(), parts.next(), parts.next())
    else {
        return Err(Failure::Refuse(ApiError::bad(format!(
            "malformed request line {line:?}"
        ))));
    };
    if method.is_empty() || !method.bytes().all(|b| b.is_ascii_uppercase()) || target.is_empty() {
        return Err(Failure::Refuse(ApiError::bad(format!(
            "malformed request line {line:?}"
        ))));
    }
    if version != "HTTP/1.1" && version != "HTTP/1.0" {
        return Err(Failure::Refuse(ApiError::new(
            505,
            format!("{version:?} is not supported; use HTTP/1.1"),
        )));
    }
    let (method, target, http10) = (
        method.to_string(),
        target.to_string(),
        version == "HTTP/1.0",
    );
    // The headers.
    let mut headers = Vec::new();
    loop {
        if used > head_limit {
            return Err(too_large("the request head"));
        }
        let line = conn
            .line(head_limit - used, "a header")
            .map_err(|f| match f {
                Failure::Refuse(_) => too_large("a header line"),
                other => other,
            })?;
        used += line.len() + 2;
        if line.is_empty() {
            break;
        }
        if headers.len() == MAX_HEADERS {
            return Err(Failure::Refuse(ApiError::new(
                431,
                format!("more than {MAX_HEADERS} header lines"),
            )));
        }
        headers.push(parse_header(&line)?);
    }
    let mut req = Request {
        method,
        target,
        headers,
        body: Vec::new(),
    };
    // Every Host header is checked by the router; here only that HTTP/1.1
    // has one.
    if req.all("host").next().is_none() && !http10 {
        return Err(Failure::Refuse(ApiError::bad(
            "an HTTP/1.1 request needs a Host header",
        )));
    }
    // The body's framing, checked before a byte of it is read.
    let chunked = match req.all("transfer-encoding").collect::<Vec<_>>().as_slice() {
        [] => false,
        [te] if te.trim().eq_ignore_ascii_case("chunked") => true,
        other => {
            return Err(Failure::Refuse(ApiError::new(
                501,
                format!(
                    "Transfer-Encoding {:?} is not supported (only chunked)",
                    other.join(", ")
                ),
            )))
        }
    };
    let length = content_length(&req)?;
    if chunked && length.is_some() {
        return Err(Failure::Refuse(ApiError::bad(
            "a request with both Transfer-Encoding and Content-Length is refused",
        )));
    }
    if let Some(len) = length {
        if len > MAX_BODY_BYTES as u64 {
            return Err(Failure::Refuse(ApiError::too_large(
                usize::try_from(len).unwrap_or(usize::MAX),
            )));
        }
    }
    let expects_continue = req
        .all("expect")
        .any(|v| v.trim().eq_ignore_ascii_case("100-continue"));
    if expects_continue && (chunked || length.unwrap_or(0) > 0) {
        let _ = conn.stream.write_all(b"HTTP/1.1 100 Continue\r\n\r\n");
    }
    let mut body = Vec::new();
    if chunked {
        read_chunked(conn, &mut body)?;
    } else if let Some(len) = length {
        // len <= MAX_BODY_BYTES, checked above.
        conn.exact(len as usize, &mut body)?;
    }
    req.body = body;
    Ok(req)
}

/// `Name: value`, the name a token (no space before the colon: RFC 9112
/// 5.1), no obsolete line folding.
fn parse_header(line: &[u8]) -> Result<(String, String), Failure> {
    let bad = |why: &str| Failure::Refuse(ApiError::bad(format!("malformed header: {why}")));
    if line.first().is_some_and(|b| *b == b' ' || *b == b'\t') {
        return Err(bad("a folded (continued) header line"));
    }
    let colon = line
        .iter()
        .position(|&b| b == b':')
        .ok_or_else(|| bad("no colon"))?;
    let (name, value) = (&line[..colon], &line[colon + 1..]);
    let token = |b: u8| b.is_ascii_alphanumeric() || b"!#$%&'*+-.^_`|~".contains(&b);
    if name.is_empty() || !name.iter().all(|&b| token(b)) {
        return Err(bad("the name is not a token"));
    }
    let value = std::str::from_utf8(value).map_err(|_| bad("the value is not UTF-8"))?;
    Ok((
        String::from_utf8_lossy(name).into_owned(),
        value.trim_matches([' ', '\t']).to_string(),
    ))
}

/// The body length from every `Content-Length` header (each may be a comma
/// list): all values must be the same decimal number (RFC 9110 8.6).
fn content_length(req: &Request) -> Result<Option<u64>, Failure> {
    let mut length: Option<u64> = None;
    for value in req.all("content-length") {
        for item in value.split(',') {
            let item = item.trim();
            let n = if !item.is_empty() && item.bytes().all(|b| b.is_ascii_digit()) {
                // Digits only: an overflow is a huge length, refused as 413.
                item.parse::<u64>().unwrap_or(u64::MAX)
            } else {
                return Err(Failure::Refuse(ApiError::bad(format!(
                    "Content-Length {item:?} is not a number"
                ))));
            };
            match length {
                Some(m) if m != n => {
                    return Err(Failure::Refuse(ApiError::bad(format!(
                        "conflicting Content-Length headers ({m} and {n})"
                    ))))
                }
                _ => length = Some(n),
            }
        }
    }
    Ok(length)
}

/// A chunked body (RFC 9112 7.1), refused with 413 once it passes
/// `MAX_BODY_BYTES`; chunk extensions and trailers are read and ignored.
fn read_chunked(conn: &mut Conn<'_>, body: &mut Vec<u8>) -> Result<(), Failure> {
    const LINE: usize = 1024;
    loop {
        let line = conn.line(LINE, "a chunk-size line")?;
        let text = String::from_utf8_lossy(&line);
        let size_text = text.split(';').next().unwrap_or("").trim();
        let size = u64::from_str_radix(size_text, 16).map_err(|_| {
            Failure::Refuse(ApiError::bad(format!("malformed chunk size {size_text:?}")))
        })?;
        if size == 0 {
            break;
        }
        let total = (body.len() as u64).saturating_add(size);
        if total > MAX_BODY_BYTES as u64 {
            return Err(Failure::Refuse(ApiError::too_large(
                usize::try_from(total).unwrap_or(usize::MAX),
            )));
        }
        conn.exact(size as usize, body)?;
        if !conn.line(LINE, "a chunk's end")?.is_empty() {
            return Err(Failure::Refuse(ApiError::bad(
                "a chunk is longer than its size",
            )));
        }
    }
    // Trailers, up to the empty line.
    let mut used = 0;
    loop {
        let line = conn.line(MAX_HEAD_BYTES, "a trailer")?;
        used += line.len() + 2;
        if line.is_empty() {
            return Ok(());
        }
        if used > MAX_HEAD_BYTES {
            return Err(Failure::Refuse(ApiError::new(
                431,
                "the trailers are too large".to_string(),
            )));
        }
    }
}

/// A response ready to send: status, content type, body.
pub(crate) struct Reply {
    pub status: u16,
    pub content_type: &'static str,
    pub body: Vec<u8>,
}

fn reason(status: u16) -> &'static str {
    match status {
        200 => "OK",
        400 => "Bad Request",
        403 => "Forbidden",
        404 => "Not Found",
        405 => "Method Not Allowed",
        408 => "Request Timeout",
        409 => "Conflict",
        413 => "Content Too Large",
        431 => "Request Header Fields Too Large",
        500 => "Internal Server Error",
        501 => "Not Implemented",
        503 => "Service Unavailable",
        505 => "HTTP Version Not Supported",
        _ => "",
    }
}

/// Writes `reply` (the head only for `HEAD`) within the write deadline, then
/// closes: the write side is shut, and what the client still sends (the
/// rest of a refused body) is read and dropped for a moment, so that the
/// client reads the answer instead of a reset.
pub(crate) fn respond(stream: &mut TcpStream, reply: &Reply, head_only: bool, timeouts: Timeouts) {
    let mut head = format!(
        "HTTP/1.1 {} {}\r\nContent-Type: {}\r\nContent-Length: {}\r\nConnection: close\r\n\
         Cache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\n",
        reply.status,
        reason(reply.status),
        reply.content_type,
        reply.body.len()
    );
    if reply.status == 405 {
        head.push_str("Allow: GET, HEAD, POST\r\n");
    }
    head.push_str("\r\n");
    let deadline = Instant::now() + timeouts.write;
    let mut ok = write_before(stream, head.as_bytes(), deadline);
    if ok && !head_only {
        ok = write_before(stream, &reply.body, deadline);
    }
    let _ = stream.flush();
    let _ = stream.shutdown(Shutdown::Write);
    if ok {
        linger(stream);
    }
}

/// Writes all of `data` unless the deadline passes first.
fn write_before(stream: &mut TcpStream, data: &[u8], deadline: Instant) -> bool {
    for piece in data.chunks(256 << 10) {
        let mut rest = piece;
        while !rest.is_empty() {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() || stream.set_write_timeout(Some(left)).is_err() {
                return false;
            }
            match stream.write(rest) {
                Ok(0) => return false,
                Ok(k) => rest = &rest[k..],
                Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
                Err(_) => return false,
            }
        }
    }
    true
}

/// Reads and drops what the client still sends, until it closes, for at
/// most a second and `2 * MAX_BODY_BYTES` bytes.
fn linger(stream: &mut TcpStream) {
    let deadline = Instant::now() + Duration::from_secs(1);
    let mut sink = [0u8; 64 << 10];
    let mut total = 0usize;
    while total < 2 * MAX_BODY_BYTES {
        let left = deadline.saturating_duration_since(Instant::now());
        if left.is_zero() || stream.set_read_timeout(Some(left)).is_err() {
            return;
        }
        match stream.read(&mut sink) {
            Ok(0) | Err(_) => return,
            Ok(k) => total += k,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_lines_parse_and_refuse_malformed_names() {
        let ok = |l: &str| match parse_header(l.as_bytes()) {
            Ok(h) => h,
            Err(_) => panic!("{l:?} refused"),
        };
        assert_eq!(
            ok("Host:  127.0.0.1:80 "),
            ("Host".to_string(), "127.0.0.1:80".to_string())
        );
        assert_eq!(ok("X-A:"), ("X-A".to_string(), String::new()));
        for bad in ["Host : x", " folded", "no colon", ":x", "Ho st: x"] {
            assert!(parse_header(bad.as_bytes()).is_err(), "{bad:?}");
        }
    }
}
