//! `lune serve`: the interactive page and its JSON API.
//!
//! The page (`assets/index.html`, `app.js`, `style.css`, `favicon.svg`) is
//! embedded in the binary with `include_str!`; nothing is fetched from the
//! network. The server binds to the loopback interface only (`127.0.0.1`),
//! never to `0.0.0.0`.
//!
//! Every change on the page sends **one** request (`POST /api/compute`) with
//! the whole point set and the options (which layers, `beta`, hull policy,
//! radius) and receives everything to draw. The JSON API and its limits are
//! described in `docs/viewer.md` and in [`api`].
//!
//! # Connections and workers
//! One thread accepts connections; each connection gets its own thread (at
//! most [`MAX_CONNECTIONS`] at once; beyond, 503 at once), which reads the
//! request under the deadlines and limits of [`http`] (a client that
//! stalls holds only its own connection, and only until [`Timeouts::read`]).
//! Cheap requests (the page, `/api/info`) are answered on that thread; the
//! heavy ones (`/api/compute`, `/api/import`, `/api/preset`) go, complete and
//! validated, to a pool of `--threads` compute workers (a bounded queue:
//! 503 when it is full). So a slow or heavy client never keeps a GET
//! waiting.
//!
//! # Robustness
//! A bad request gets a 4xx status and a JSON body `{"error": "..."}`. A
//! handler that fails unexpectedly (a panic in a library) is caught with
//! [`std::panic::catch_unwind`], answered with 500 and a message, and the
//! server keeps running.

pub mod api;
mod compute;
pub mod http;

use std::fmt;
use std::net::{Ipv4Addr, SocketAddr, TcpListener, TcpStream};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering::SeqCst};
use std::sync::mpsc::{self, Receiver, SyncSender, TrySendError};
use std::sync::{Arc, Mutex};
use std::thread;
use std::time::{Duration, Instant};

pub use api::{ApiError, MAX_BODY_BYTES, MAX_POINTS};
use http::{Incoming, Reply, Request};
pub use http::{Timeouts, MAX_HEADERS, MAX_HEAD_BYTES};

/// The page, embedded at build time.
const INDEX_HTML: &str = include_str!("../../assets/index.html");
/// The page's script (plain JavaScript, no framework).
const APP_JS: &str = include_str!("../../assets/app.js");
/// The page's style sheet.
const STYLE_CSS: &str = include_str!("../../assets/style.css");
/// The page's icon (a browser asks for `/favicon.ico` without a link).
const FAVICON_SVG: &str = include_str!("../../assets/favicon.svg");

/// Most connections open at once (each holds a thread until its answer is
/// written or its deadline passes); one more is answered 503 at once.
pub const MAX_CONNECTIONS: usize = 64;
/// Heavy requests waiting for a compute worker, per worker; beyond, 503.
const QUEUE_PER_WORKER: usize = 8;

/// Options of `lune serve`.
#[derive(Clone, Debug)]
pub struct ServeOptions {
    /// TCP port on 127.0.0.1; `0` picks a free port (tests use this).
    pub port: u16,
    /// Number of compute workers (at least 1).
    pub threads: usize,
    /// Print the address and one line per request on stderr.
    pub verbose: bool,
    /// The deadlines of a connection.
    pub timeouts: Timeouts,
}

impl Default for ServeOptions {
    fn default() -> Self {
        ServeOptions {
            port: 8080,
            threads: 2,
            verbose: true,
            timeouts: Timeouts::default(),
        }
    }
}

/// The arguments of `lune serve`.
#[derive(Clone, Debug, clap::Args)]
pub struct ServeArgs {
    /// TCP port on 127.0.0.1 (loopback only); 0 picks a free port and prints it.
    #[arg(long, default_value_t = 8080)]
    pub port: u16,
    /// Compute workers (the page and /api/info are answered beside them).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u16).range(1..=64))]
    pub threads: u16,
    /// Do not log one line per request on stderr.
    #[arg(long)]
    pub quiet: bool,
}

impl ServeArgs {
    /// The options these arguments stand for.
    pub fn options(&self) -> ServeOptions {
        ServeOptions {
            port: self.port,
            threads: usize::from(self.threads),
            verbose: !self.quiet,
            timeouts: Timeouts::default(),
        }
    }
}

/// Help text after `lune serve --help`.
pub const AFTER_HELP: &str = "\
The page: click to add points, drag to move them, right-click (or hover + Delete) to remove;
Draw Voronoi, Draw RNG, Remove Edges (the thesis's CR step; deleted edges dashed, with |pq|,
d_i, d_j on hover), Reset; every lune graph as a layer with a live comparison table; the CRWN
panel (reference sample, noisy copy, the prune-circle walk step by step); presets; import and
export of the point set in the input format; SVG export.

The server binds 127.0.0.1 only; a request must arrive within 10 s (408), its head within
16 KiB (431), its body within 16 MiB (413). JSON API and limits: docs/viewer.md.

EXAMPLES
  lune serve                 # then open http://127.0.0.1:8080/
  lune serve --port 0        # a free port, printed on stderr";

/// Why the server could not start.
#[derive(Debug)]
pub enum ServeError {
    /// The loopback address could not be bound (port in use, no permission).
    Bind {
        /// The port that was asked for.
        port: u16,
        /// The operating system's message.
        message: String,
    },
}

impl fmt::Display for ServeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ServeError::Bind { port, message } => {
                write!(f, "cannot listen on 127.0.0.1:{port}: {message}")
            }
        }
    }
}

impl std::error::Error for ServeError {}

/// A bound server, not yet answering. [`Server::run`] answers until
/// [`ServerHandle::shutdown`] is called (get the handle before `run`).
pub struct Server {
    listener: TcpListener,
    addr: SocketAddr,
    options: ServeOptions,
    stop: Arc<AtomicBool>,
}

/// A handle that stops a running [`Server`] from another thread.
#[derive(Clone)]
pub struct ServerHandle {
    addr: SocketAddr,
    stop: Arc<AtomicBool>,
}

impl ServerHandle {
    /// Stops accepting; `run` returns once the compute workers have finished
    /// the requests they are answering. Connections already accepted are
    /// answered or end at their deadline.
    pub fn shutdown(&self) {
        self.stop.store(true, SeqCst);
        // Wake the accepting thread.
        let _ = TcpStream::connect_timeout(&self.addr, Duration::from_secs(1));
    }
}

/// A heavy request for a compute worker, and where its reply goes.
type Job = Box<dyn FnOnce() + Send>;

impl Server {
    /// Binds `127.0.0.1:port` (loopback only).
    pub fn bind(options: ServeOptions) -> Result<Server, ServeError> {
        let want = SocketAddr::from((Ipv4Addr::LOCALHOST, options.port));
        let bind_error = |e: std::io::Error| ServeError::Bind {
            port: options.port,
            message: e.to_string(),
        };
        let listener = TcpListener::bind(want).map_err(bind_error)?;
        let addr = listener.local_addr().map_err(bind_error)?;
        Ok(Server {
            listener,
            addr,
            options,
            stop: Arc::new(AtomicBool::new(false)),
        })
    }

    /// The address actually bound (the port is the chosen one when `port`
    /// was 0).
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// Answers requests until the handle is shut down.
    pub fn run(self) {
        let threads = self.options.threads.max(1);
        let (jobs, queue) = mpsc::sync_channel::<Job>(threads * QUEUE_PER_WORKER);
        let queue = Arc::new(Mutex::new(queue));
        let workers: Vec<_> = (0..threads)
            .map(|_| {
                let queue = Arc::clone(&queue);
                let stop = Arc::clone(&self.stop);
                thread::spawn(move || work(&queue, &stop))
            })
            .collect();
        let open = Arc::new(AtomicUsize::new(0));
        for conn in self.listener.incoming() {
            if self.stop.load(SeqCst) {
                break;
            }
            let Ok(mut stream) = conn else { continue };
            let started = Instant::now();
            let timeouts = self.options.timeouts;
            if open.load(SeqCst) >= MAX_CONNECTIONS {
                let busy = ApiError::new(
                    503,
                    format!("more than {MAX_CONNECTIONS} connections are open; try again"),
                );
                let quick = Timeouts {
                    read: Duration::ZERO,
                    write: Duration::from_millis(200),
                };
                http::respond(&mut stream, &error_reply(&busy), false, quick);
                continue;
            }
            open.fetch_add(1, SeqCst);
            let mine = Arc::clone(&open);
            let jobs = jobs.clone();
            let (addr, verbose) = (self.addr, self.options.verbose);
            let spawned = thread::Builder::new().spawn(move || {
                let _open = Counted(mine);
                serve_connection(&mut stream, started, timeouts, addr, verbose, &jobs);
            });
            if spawned.is_err() {
                open.fetch_sub(1, SeqCst);
            }
        }
        drop(jobs);
        for w in workers {
            // A worker ends by the stop flag; a panic is caught per request.
            let _ = w.join();
        }
    }

    /// A handle to stop this server once it runs.
    pub fn handle(&self) -> ServerHandle {
        ServerHandle {
            addr: self.addr,
            stop: Arc::clone(&self.stop),
        }
    }
}

/// One open connection, counted until its thread ends (even by a panic).
struct Counted(Arc<AtomicUsize>);

impl Drop for Counted {
    fn drop(&mut self) {
        self.0.fetch_sub(1, SeqCst);
    }
}

/// A compute worker: runs jobs until the server stops.
fn work(queue: &Mutex<Receiver<Job>>, stop: &AtomicBool) {
    loop {
        if stop.load(SeqCst) {
            return;
        }
        let job = match queue.lock() {
            Ok(q) => q.recv_timeout(Duration::from_millis(100)),
            Err(_) => return,
        };
        match job {
            Ok(job) => job(),
            Err(mpsc::RecvTimeoutError::Timeout) => {}
            Err(mpsc::RecvTimeoutError::Disconnected) => return,
        }
    }
}

/// `lune serve`: binds 127.0.0.1:`port`, prints the address and answers
/// until the process is stopped.
pub fn run(opts: ServeOptions) -> Result<(), ServeError> {
    let server = Server::bind(opts)?;
    eprintln!(
        "lune serve: http://{}/ (loopback only; Ctrl-C stops)",
        server.addr()
    );
    server.run();
    Ok(())
}

fn json_reply(status: u16, value: &serde_json::Value) -> Reply {
    Reply {
        status,
        content_type: "application/json; charset=utf-8",
        body: value.to_string().into_bytes(),
    }
}

fn error_reply(e: &ApiError) -> Reply {
    json_reply(e.status, &serde_json::json!({ "error": e.message }))
}

fn asset(content_type: &'static str, text: &str) -> Reply {
    Reply {
        status: 200,
        content_type,
        body: text.as_bytes().to_vec(),
    }
}

/// Reads one request from a connection, answers it, closes.
fn serve_connection(
    stream: &mut TcpStream,
    started: Instant,
    timeouts: Timeouts,
    addr: SocketAddr,
    verbose: bool,
    jobs: &SyncSender<Job>,
) {
    let _ = stream.set_nodelay(true);
    let mut request = match http::read_request(stream, timeouts, started) {
        Incoming::Request(r) => r,
        Incoming::Refused(e) => {
            if verbose {
                eprintln!("(refused) -> {} {}", e.status, e.message);
            }
            http::respond(stream, &error_reply(&e), false, timeouts);
            return;
        }
        Incoming::Gone => return,
    };
    let reply = match plan(&request, addr) {
        Plan::Now(reply) => reply,
        Plan::Heavy => {
            let heavy = HeavyRequest {
                path: path_of(&request.target).to_string(),
                body: std::mem::take(&mut request.body),
            };
            dispatch(heavy, jobs)
        }
    };
    if verbose {
        eprintln!(
            "{} {} -> {} ({} bytes, {:.3} s)",
            request.method,
            request.target,
            reply.status,
            reply.body.len(),
            started.elapsed().as_secs_f64()
        );
    }
    http::respond(stream, &reply, request.method == "HEAD", timeouts);
}

/// What a heavy request needs on the worker: its path and body.
struct HeavyRequest {
    path: String,
    body: Vec<u8>,
}

/// Sends a heavy request to the compute pool and waits for its reply; 503
/// when the queue is full.
fn dispatch(req: HeavyRequest, jobs: &SyncSender<Job>) -> Reply {
    let (tx, rx) = mpsc::channel::<Reply>();
    let job: Job = Box::new(move || {
        let reply = guarded(|| heavy(&req));
        let _ = tx.send(reply);
    });
    match jobs.try_send(job) {
        Ok(()) => rx.recv().unwrap_or_else(|_| {
            error_reply(&ApiError::new(503, "the server is stopping".to_string()))
        }),
        Err(TrySendError::Full(_)) => error_reply(&ApiError::new(
            503,
            "every compute worker is busy and the queue is full; try again".to_string(),
        )),
        Err(TrySendError::Disconnected(_)) => {
            error_reply(&ApiError::new(503, "the server is stopping".to_string()))
        }
    }
}

/// Runs a handler; its error becomes a 4xx/5xx reply, and a panic inside it a
/// 500 with the panic's message (the worker thread survives).
fn guarded(handler: impl FnOnce() -> Result<Reply, ApiError>) -> Reply {
    match catch_unwind(AssertUnwindSafe(handler)) {
        Ok(Ok(reply)) => reply,
        Ok(Err(e)) => error_reply(&e),
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".to_string());
            error_reply(&ApiError::new(500, format!("internal error: {what}")))
        }
    }
}

/// `host` names this server on the loopback interface (`127.0.0.1:P`,
/// `localhost:P`, `[::1]:P`, or the name alone).
fn host_is_loopback(host: &str, addr: SocketAddr) -> bool {
    let host = host.to_ascii_lowercase();
    let port = addr.port().to_string();
    ["127.0.0.1", "localhost", "[::1]"]
        .iter()
        .any(|name| host == *name || host == format!("{name}:{port}"))
}

/// Every `Host` header names this loopback server, and there is at most one:
/// a page from another site that resolves its own name to 127.0.0.1 (DNS
/// rebinding) is refused, whichever header a proxy or a browser reads.
fn check_hosts(request: &Request, addr: SocketAddr) -> Result<(), ApiError> {
    let hosts: Vec<&str> = request.all("host").collect();
    if let Some(foreign) = hosts.iter().find(|h| !host_is_loopback(h, addr)) {
        return Err(ApiError::new(
            403,
            format!("the Host header {foreign:?} does not name this loopback server"),
        ));
    }
    if hosts.len() > 1 {
        return Err(ApiError::bad(format!(
            "{} Host headers; a request has one",
            hosts.len()
        )));
    }
    Ok(())
}

fn path_of(target: &str) -> &str {
    target.split('?').next().unwrap_or("")
}

/// How a request is answered.
enum Plan {
    /// At once, on the connection's thread (the page, `/api/info`, errors).
    Now(Reply),
    /// By a compute worker.
    Heavy,
}

fn plan(request: &Request, addr: SocketAddr) -> Plan {
    if let Err(e) = check_hosts(request, addr) {
        return Plan::Now(error_reply(&e));
    }
    let path = path_of(&request.target);
    let method = request.method.as_str();
    let get = method == "GET" || method == "HEAD";
    let reply = match (get, method, path) {
        (true, _, "/" | "/index.html") => asset("text/html; charset=utf-8", INDEX_HTML),
        (true, _, "/app.js") => asset("text/javascript; charset=utf-8", APP_JS),
        (true, _, "/style.css") => asset("text/css; charset=utf-8", STYLE_CSS),
        (true, _, "/favicon.svg" | "/favicon.ico") => asset("image/svg+xml", FAVICON_SVG),
        (_, "GET", "/api/info") => json_reply(200, &compute::info()),
        (_, "POST", "/api/compute" | "/api/import" | "/api/preset") => return Plan::Heavy,
        (
            _,
            _,
            "/" | "/index.html" | "/app.js" | "/style.css" | "/favicon.svg" | "/favicon.ico"
            | "/api/info",
        ) => error_reply(&ApiError::new(
            405,
            format!("{method} is not allowed on {path}; use GET"),
        )),
        (_, _, "/api/compute" | "/api/import" | "/api/preset") => error_reply(&ApiError::new(
            405,
            format!("{method} is not allowed on {path}; use POST"),
        )),
        _ => error_reply(&ApiError::new(404, format!("no such page: {path}"))),
    };
    Plan::Now(reply)
}

/// A heavy request, on a compute worker.
fn heavy(req: &HeavyRequest) -> Result<Reply, ApiError> {
    match req.path.as_str() {
        "/api/compute" => {
            let parsed = api::ComputeRequest::from_json(&req.body)?;
            Ok(Reply {
                status: 200,
                content_type: "application/json; charset=utf-8",
                body: compute::compute(&parsed)?.into_bytes(),
            })
        }
        "/api/import" => Ok(json_reply(200, &compute::import(&req.body)?)),
        "/api/preset" => {
            let parsed = api::PresetRequest::from_json(&req.body)?;
            Ok(json_reply(200, &compute::preset(&parsed)?))
        }
        other => Err(ApiError::new(404, format!("no such page: {other}"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panicking_handler_becomes_a_500_with_its_message() {
        let reply = guarded(|| panic!("invariant broken: test"));
        assert_eq!(reply.status, 500);
        let body: serde_json::Value = serde_json::from_slice(&reply.body).expect("json");
        assert_eq!(body["error"], "internal error: invariant broken: test");
        let reply = guarded(|| Err(ApiError::bad("nope")));
        assert_eq!(reply.status, 400);
        let reply = guarded(|| Ok(asset("text/plain", "ok")));
        assert_eq!((reply.status, reply.body), (200, b"ok".to_vec()));
    }
}
