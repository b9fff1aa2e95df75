//! The external-process backend: spawns a bridge command (`sh -c CMD`, from the command line only)
//! and speaks the JSON Lines protocol of `docs/protocol.md` over its stdin and stdout. The bridge's
//! stderr is passed through, each line prefixed with `[bridge]`. Every fault is a `BackendError`
//! naming the step and what went wrong: the bridge fails to start, exits, hangs past the timeout,
//! prints a line that is not JSON or not the protocol, replies to another id, or speaks another
//! protocol version.

use super::protocol::{GuardName, PROTOCOL_VERSION, PROTOCOL_VERSIONS, ProbeInfo, Reply, Request};
use super::{Backend, BackendError, GoalReport, Observation, Trajectory};
use std::io::{BufRead, BufReader, Read, Write};
use std::os::unix::process::CommandExt;
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{Receiver, RecvTimeoutError, sync_channel};
use std::time::Duration;

/// The longest line a bridge may print on its stdout (a protocol message is one short line).
pub const MAX_LINE_BYTES: usize = 1 << 20;
/// A bridge's stderr lines are passed through cut to this many bytes.
const MAX_STDERR_LINE_BYTES: usize = 4096;
/// How many of the bridge's lines may wait to be read before its reader thread stops reading.
const PENDING_LINES: usize = 16;

enum Line {
    Text(String),
    TooLong,
    Closed,
}

/// What one bounded read of a line gave.
enum Bounded {
    Line,
    TooLong,
    End,
}

/// Read one line into `buf` (without its line break), reading at most `limit + 1` bytes of it.
fn read_bounded(reader: &mut impl BufRead, limit: usize, buf: &mut Vec<u8>) -> std::io::Result<Bounded> {
    buf.clear();
    let n = Read::take(&mut *reader, limit as u64 + 1).read_until(b'\n', buf)?;
    if n == 0 {
        return Ok(Bounded::End);
    }
    if buf.last() == Some(&b'\n') {
        buf.pop();
        if buf.last() == Some(&b'\r') {
            buf.pop();
        }
        return Ok(Bounded::Line);
    }
    Ok(if buf.len() > limit {
        Bounded::TooLong
    } else {
        Bounded::Line
    })
}

/// What seqasub tells a bridge at the handshake, and where its request ids start.
#[derive(Clone, Debug, PartialEq)]
pub struct Handshake {
    /// The probe the hierarchy assumes.
    pub probe: ProbeInfo,
    /// The guards the hierarchy's motions use; a bridge that lacks one is refused at once.
    pub guards: Vec<GuardName>,
    /// The first request's id: 1, or after a resume one more than the log's requests.
    pub first_id: u64,
    /// A bridge whose probe differs from the hierarchy's is run with a warning, not refused
    /// (`--allow-probe-mismatch`).
    pub allow_probe_mismatch: bool,
}

/// The external-process backend (see the module's documentation).
pub struct Process {
    child: Child,
    stdin: Option<ChildStdin>,
    lines: Receiver<Line>,
    timeout: Duration,
    next_id: u64,
    handshake: Handshake,
    /// The version the bridge chose, once the handshake is done.
    protocol: Option<u32>,
    /// Where the bridge said the probe is, until the first request asks.
    at: Option<[f64; 3]>,
    /// The bridge's name and version, from its handshake.
    pub bridge: String,
    /// The bridge's own probe, if its handshake said.
    pub bridge_probe: Option<ProbeInfo>,
    /// What the handshake let pass with a warning (`Handshake::allow_probe_mismatch`).
    warnings: Vec<String>,
    /// The contact force above which the robot stops itself (N), if its handshake said.
    force_limit: Option<f64>,
}

/// A bridge's bytes as text a terminal shows as it is: invalid UTF-8 replaced, control characters
/// (escape sequences) and bidirectional overrides as `?`.
fn printable(bytes: &[u8]) -> String {
    seqasub_lang::diagnostics::one_line(&String::from_utf8_lossy(bytes))
}

fn truncate(line: &str) -> String {
    let mut s: String = line.chars().take(120).collect();
    if s.len() < line.len() {
        s.push_str("...");
    }
    s
}

impl Process {
    /// Spawn the bridge; the handshake comes before its first request.
    pub fn spawn(command: &str, timeout: Duration, handshake: Handshake) -> Result<Process, BackendError> {
        // Its own process group, so that stopping the bridge stops whatever `sh -c` started.
        let mut child = Command::new("sh")
            .arg("-c")
            .arg(command)
            .process_group(0)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|source| BackendError::Start {
                command: command.to_string(),
                source,
            })?;
        let stdout = child
            .stdout
            .take()
            .ok_or_else(|| BackendError::Other("the bridge has no stdout".into()))?;
        let stderr = child
            .stderr
            .take()
            .ok_or_else(|| BackendError::Other("the bridge has no stderr".into()))?;
        // Bounded both ways: a line is at most MAX_LINE_BYTES, and at most PENDING_LINES wait.
        let (sender, lines) = sync_channel(PENDING_LINES);
        std::thread::spawn(move || {
            let mut reader = BufReader::new(stdout);
            let mut buf = Vec::new();
            loop {
                let line = match read_bounded(&mut reader, MAX_LINE_BYTES, &mut buf) {
                    Ok(Bounded::Line) => Line::Text(String::from_utf8_lossy(&buf).into_owned()),
                    Ok(Bounded::TooLong) => Line::TooLong,
                    Ok(Bounded::End) | Err(_) => Line::Closed,
                };
                let last = !matches!(line, Line::Text(_));
                if sender.send(line).is_err() || last {
                    return;
                }
            }
        });
        std::thread::spawn(move || {
            let mut reader = BufReader::new(stderr);
            let mut buf = Vec::new();
            loop {
                match read_bounded(&mut reader, MAX_STDERR_LINE_BYTES, &mut buf) {
                    Ok(Bounded::Line) => eprintln!("[bridge] {}", printable(&buf)),
                    Ok(Bounded::TooLong) => {
                        buf.truncate(MAX_STDERR_LINE_BYTES);
                        eprintln!("[bridge] {} ... (line cut)", printable(&buf));
                        if reader.skip_until(b'\n').is_err() {
                            return;
                        }
                    }
                    Ok(Bounded::End) | Err(_) => return,
                }
            }
        });
        let stdin = child.stdin.take();
        Ok(Process {
            child,
            stdin,
            lines,
            timeout,
            next_id: handshake.first_id.max(1),
            handshake,
            protocol: None,
            at: None,
            bridge: String::new(),
            bridge_probe: None,
            warnings: Vec::new(),
            force_limit: None,
        })
    }

    /// Shake hands, once, before the first request: the version (one of `PROTOCOL_VERSIONS`),
    /// the guards the hierarchy needs among the bridge's capabilities, and its probe's radius,
    /// press and offsets, where it states them, within `PROBE_TOLERANCE` of the hierarchy's (or,
    /// with `allow_probe_mismatch`, a warning). Done once, by `Backend::connect` (the command line
    /// calls it after the run log's header is written, so that a failed handshake leaves a log
    /// to resume) or else by the first request.
    fn handshake(&mut self) -> Result<(), BackendError> {
        if self.protocol.is_some() {
            return Ok(());
        }
        let hello = Request::Hello {
            protocol: PROTOCOL_VERSION,
            client: format!("seqasub {}", env!("CARGO_PKG_VERSION")),
            versions: PROTOCOL_VERSIONS.to_vec(),
            probe: Some(self.handshake.probe),
            guards: self.handshake.guards.clone(),
        };
        self.send(&hello, "the handshake")?;
        let (protocol, bridge, capabilities, probe, at, force_limit) = match self.receive("the handshake")? {
            Reply::Hello {
                protocol,
                bridge,
                capabilities,
                probe,
                at,
                force_limit,
            } => (protocol, bridge, capabilities, probe, at, force_limit),
            other => return Err(self.unexpected("the handshake", &other)),
        };
        let refuse = |me: &mut Process, message: String| {
            me.kill();
            Err(BackendError::Protocol(format!("the handshake failed: {message}")))
        };
        if !PROTOCOL_VERSIONS.contains(&protocol) {
            return refuse(
                self,
                format!("the bridge speaks protocol version {protocol}; this seqasub speaks versions 1 and 2"),
            );
        }
        for guard in &self.handshake.guards {
            let name = guard_name(*guard);
            if !capabilities.iter().any(|c| c == name) {
                return refuse(
                    self,
                    format!(
                        "the bridge does not announce the `{name}` capability, which the hierarchy's motions need (it announces {})",
                        if capabilities.is_empty() {
                            "none".to_string()
                        } else {
                            capabilities.join(", ")
                        }
                    ),
                );
            }
        }
        if let Some(p) = probe {
            let mismatches = self.handshake.probe.mismatches(&p);
            if !mismatches.is_empty() {
                if !self.handshake.allow_probe_mismatch {
                    return refuse(
                        self,
                        format!(
                            "{} (a belief built for another probe is wrong everywhere; `--allow-probe-mismatch` runs anyway, with a warning)",
                            mismatches.join("; ")
                        ),
                    );
                }
                for m in mismatches {
                    eprintln!("warning: {m}");
                    self.warnings.push(format!("{m}, let pass by --allow-probe-mismatch"));
                }
            }
        }
        if let Some(at) = at
            && !at
                .iter()
                .all(|v| v.is_finite() && v.abs() <= seqasub_lang::MAX_COORDINATE)
        {
            return refuse(
                self,
                format!("the bridge's handshake says the probe is at {at:?}, not a position within the workspace"),
            );
        }
        if let Some(limit) = force_limit
            && !(limit.is_finite() && limit > 0.0)
        {
            return refuse(
                self,
                format!("the bridge's handshake gives a force limit of {limit} N, not a positive number"),
            );
        }
        self.protocol = Some(protocol);
        self.force_limit = force_limit;
        self.bridge = bridge;
        self.bridge_probe = probe;
        self.at = at;
        Ok(())
    }

    /// Stop the bridge and everything in its process group.
    fn kill(&mut self) {
        let _ = Command::new("kill")
            .args(["-KILL", "--", &format!("-{}", self.child.id())])
            .stderr(Stdio::null())
            .status();
        let _ = self.child.kill();
        let _ = self.child.wait();
    }

    fn exit_status(&mut self) -> String {
        std::thread::sleep(Duration::from_millis(50));
        match self.child.try_wait() {
            Ok(Some(status)) => match status.code() {
                Some(127) => "exit status 127: command not found?".to_string(),
                Some(code) => format!("exit status {code}"),
                None => "killed by a signal".to_string(),
            },
            _ => "still running".to_string(),
        }
    }

    fn send(&mut self, request: &Request, at: &str) -> Result<(), BackendError> {
        let line =
            serde_json::to_string(request).map_err(|e| BackendError::Other(format!("cannot encode a request: {e}")))?;
        let result = match self.stdin.as_mut() {
            Some(stdin) => writeln!(stdin, "{line}").and_then(|_| stdin.flush()),
            None => Err(std::io::Error::other("stdin closed")),
        };
        result.map_err(|_| {
            let status = self.exit_status();
            BackendError::Exited {
                status,
                during: at.to_string(),
                stopped_reading: true,
            }
        })
    }

    fn receive(&mut self, at: &str) -> Result<Reply, BackendError> {
        match self.lines.recv_timeout(self.timeout) {
            Ok(Line::Text(line)) => {
                let value: serde_json::Value = serde_json::from_str(&line).map_err(|_| {
                    BackendError::Protocol(format!(
                        "the bridge printed a line that is not JSON during {at}: `{}`",
                        truncate(&line)
                    ))
                })?;
                let reply: Reply = serde_json::from_value(value).map_err(|e| {
                    BackendError::Protocol(format!(
                        "the bridge printed a line that is not a protocol message during {at} ({e}): `{}`",
                        truncate(&line)
                    ))
                })?;
                if let Reply::Error { message, .. } = &reply {
                    return Err(BackendError::Reported {
                        during: at.to_string(),
                        message: message.clone(),
                    });
                }
                Ok(reply)
            }
            Ok(Line::TooLong) => {
                self.kill();
                Err(BackendError::Protocol(format!(
                    "the bridge printed a line longer than {} MiB during {at}; a protocol message is one short line",
                    MAX_LINE_BYTES >> 20
                )))
            }
            Ok(Line::Closed) | Err(RecvTimeoutError::Disconnected) => {
                let status = self.exit_status();
                Err(BackendError::Exited {
                    status,
                    during: at.to_string(),
                    stopped_reading: false,
                })
            }
            Err(RecvTimeoutError::Timeout) => {
                self.kill();
                Err(BackendError::Timeout {
                    seconds: self.timeout.as_secs_f64(),
                    during: at.to_string(),
                })
            }
        }
    }

    fn unexpected(&mut self, at: &str, reply: &Reply) -> BackendError {
        self.kill();
        BackendError::Protocol(format!(
            "the bridge sent `{}` during {at}",
            serde_json::to_string(reply).unwrap_or_default()
        ))
    }

    fn check_id(&mut self, at: &str, expected: u64, got: u64) -> Result<(), BackendError> {
        if expected != got {
            self.kill();
            return Err(BackendError::Protocol(format!(
                "the bridge replied to request id {got} during {at}, but seqasub waits for id {expected}"
            )));
        }
        Ok(())
    }
}

/// A bridge's `infeasible` reply as the error the interpreter acts on.
fn infeasible(reason: String) -> BackendError {
    BackendError::Infeasible(if reason.trim().is_empty() {
        "the bridge gave no reason".to_string()
    } else {
        reason
    })
}

fn guard_name(g: GuardName) -> &'static str {
    match g {
        GuardName::Contact => "contact",
        GuardName::Release => "release",
    }
}

impl Backend for Process {
    fn name(&self) -> &str {
        "process"
    }

    fn connect(&mut self) -> Result<(), BackendError> {
        self.handshake()
    }

    fn execute(&mut self, step: usize, t: &Trajectory) -> Result<Observation, BackendError> {
        self.handshake()?;
        let id = self.next_id;
        self.next_id += 1;
        let at = format!("step {step} (request id {id})");
        let request = Request::execute(id, step, t);
        self.send(&request, &at)?;
        match self.receive(&at)?.into_observation() {
            Ok((got, observation)) => {
                self.check_id(&at, id, got)?;
                if let (Some(force), Some(limit)) = (observation.force, self.force_limit)
                    && force > limit
                {
                    return Err(BackendError::ProtectiveStop { force, limit });
                }
                Ok(observation)
            }
            Err(Reply::Infeasible {
                id: got,
                reason,
                at: moved,
            }) => {
                self.check_id(&at, id, got)?;
                // The robot moved before it refused: the next transfer starts where it is.
                if let Some(p) = moved {
                    if !p
                        .iter()
                        .all(|v| v.is_finite() && v.abs() <= seqasub_lang::MAX_COORDINATE)
                    {
                        return Err(BackendError::Protocol(format!(
                            "the bridge's `infeasible` during {at} says the probe is at {p:?}, not a position within the workspace"
                        )));
                    }
                    self.at = Some(p);
                }
                Err(infeasible(reason))
            }
            Err(other) => Err(self.unexpected(&at, &other)),
        }
    }

    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    fn position(&mut self, _step: usize) -> Result<Option<[f64; 3]>, BackendError> {
        self.handshake()?;
        Ok(self.at.take())
    }

    fn reach(&mut self, target: [f64; 3]) -> Result<GoalReport, BackendError> {
        self.handshake()?;
        let id = self.next_id;
        self.next_id += 1;
        let at = format!("the goal motion (request id {id})");
        self.send(&Request::Goal { id, target }, &at)?;
        match self.receive(&at)? {
            Reply::Infeasible { id: got, reason, .. } => {
                self.check_id(&at, id, got)?;
                Err(infeasible(reason))
            }
            Reply::Reached { id: got, reached } => {
                self.check_id(&at, id, got)?;
                if reached.iter().any(|v| !v.is_finite()) {
                    return Err(BackendError::Protocol(format!(
                        "the bridge reported an impossible position during {at}"
                    )));
                }
                Ok(GoalReport { reached })
            }
            other => Err(self.unexpected(&at, &other)),
        }
    }
}

impl Drop for Process {
    fn drop(&mut self) {
        if self.stdin.is_some() {
            let line = serde_json::to_string(&Request::Shutdown).unwrap_or_default();
            if let Some(stdin) = self.stdin.as_mut() {
                let _ = writeln!(stdin, "{line}");
                let _ = stdin.flush();
            }
            self.stdin = None;
        }
        for _ in 0..20 {
            if let Ok(Some(_)) = self.child.try_wait() {
                return;
            }
            std::thread::sleep(Duration::from_millis(25));
        }
        self.kill();
        let _ = self.child.wait();
    }
}
