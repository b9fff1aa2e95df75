//! The language server's transport: JSON-RPC messages framed by `Content-Length` headers on stdin
//! and stdout, read one at a time with every size bounded. `lsp-server`'s own reader allocates
//! whatever `Content-Length` says (`99999999999999` aborted the process) and reads a header line
//! of any length; this one reads at most [`MAX_MESSAGE`] bytes of a body and [`MAX_HEADER_LINE`]
//! of a header, skips an oversized body without keeping it, and reports a body that is not a
//! JSON-RPC message as refused instead of ending the session.

use lsp_server::{Message, RequestId};
use std::io::{self, BufRead, Read, Write};

/// The largest message body read: a document at the `.hier` limit (8 MiB) with every byte
/// escaped in JSON (up to six bytes each) fits.
pub const MAX_MESSAGE: u64 = 64 << 20;
/// The longest header line.
const MAX_HEADER_LINE: u64 = 1024;
/// The most header lines of one message.
const MAX_HEADERS: usize = 32;
/// How much of a refused body is kept to find its `id`.
const KEPT: u64 = 4096;

/// What one read from the client gives.
pub enum Incoming {
    Message(Message),
    /// A message that was read and dropped: too large, not UTF-8, or not JSON-RPC. The `id` is
    /// the request's, when its start shows one, so that the request can be answered.
    Refused {
        id: Option<RequestId>,
        why: String,
    },
    /// The client closed its end.
    End,
}

/// Read the next message. An error is a broken stream (a header that is not one, or the input
/// failing): the framing is lost and the session cannot go on.
pub fn read(input: &mut impl BufRead) -> io::Result<Incoming> {
    let mut size: Option<u64> = None;
    let mut headers = 0;
    loop {
        let mut line = Vec::new();
        if input.by_ref().take(MAX_HEADER_LINE).read_until(b'\n', &mut line)? == 0 {
            return Ok(Incoming::End);
        }
        let Some(text) = line.strip_suffix(b"\r\n") else {
            return Err(broken(format!(
                "a header line that does not end in CRLF within {MAX_HEADER_LINE} bytes: {}",
                excerpt(&line)
            )));
        };
        if text.is_empty() {
            break;
        }
        headers += 1;
        if headers > MAX_HEADERS {
            return Err(broken(format!("more than {MAX_HEADERS} header lines")));
        }
        let text = String::from_utf8_lossy(text);
        let Some((name, value)) = text.split_once(':') else {
            return Err(broken(format!("a header without `:`: {}", excerpt(text.as_bytes()))));
        };
        if name.trim().eq_ignore_ascii_case("Content-Length") {
            let n = value.trim().parse::<u64>().map_err(|_| {
                broken(format!(
                    "a Content-Length that is not a size: {}",
                    excerpt(value.as_bytes())
                ))
            })?;
            size = Some(n);
        }
    }
    let size = size.ok_or_else(|| broken("a message without Content-Length".into()))?;
    if size > MAX_MESSAGE {
        let mut start = Vec::new();
        input.by_ref().take(KEPT.min(size)).read_to_end(&mut start)?;
        let rest = size - start.len() as u64;
        let skipped = io::copy(&mut input.by_ref().take(rest), &mut io::sink())?;
        if skipped < rest {
            return Ok(Incoming::End);
        }
        return Ok(Incoming::Refused {
            id: request_id(&start),
            why: format!(
                "a message of {size} bytes, over the limit of {} MiB: it was not read",
                MAX_MESSAGE >> 20
            ),
        });
    }
    let mut body = Vec::new();
    input.by_ref().take(size).read_to_end(&mut body)?;
    if (body.len() as u64) < size {
        return Ok(Incoming::End);
    }
    match serde_json::from_slice::<Message>(&body) {
        Ok(message) => Ok(Incoming::Message(message)),
        Err(e) => Ok(Incoming::Refused {
            id: request_id(&body),
            why: format!("a message that is not JSON-RPC ({e}): {}", excerpt(&body)),
        }),
    }
}

/// Write one message.
pub fn write(output: &mut impl Write, message: Message) -> io::Result<()> {
    message.write(output)?;
    output.flush()
}

fn broken(why: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidData, why)
}

/// The start of some bytes, made safe to print: at most 60 characters, control characters and
/// bidirectional overrides as `?`.
fn excerpt(bytes: &[u8]) -> String {
    let text = String::from_utf8_lossy(&bytes[..bytes.len().min(240)]);
    let start: String = text.chars().take(60).collect();
    let shown = seqasub_lang::diagnostics::one_line(&start);
    format!("`{shown}`")
}

/// The `"id"` of a request from the start of its body: a number or a string without escapes.
fn request_id(start: &[u8]) -> Option<RequestId> {
    let text = String::from_utf8_lossy(start);
    let mut rest = &text[text.find("\"id\"")? + 4..];
    rest = rest.trim_start().strip_prefix(':')?.trim_start();
    if let Some(s) = rest.strip_prefix('"') {
        let end = s.find(['"', '\\'])?;
        return (s.as_bytes().get(end) == Some(&b'"')).then(|| RequestId::from(s[..end].to_string()));
    }
    let end = rest
        .find(|c: char| !(c.is_ascii_digit() || c == '-'))
        .unwrap_or(rest.len());
    rest[..end].parse::<i32>().ok().map(RequestId::from)
}

#[cfg(test)]
mod tests {
    use super::{Incoming, MAX_MESSAGE, read, request_id};
    use lsp_server::RequestId;
    use std::io::Cursor;

    fn one(bytes: &[u8]) -> Incoming {
        read(&mut Cursor::new(bytes.to_vec())).expect("framing")
    }

    #[test]
    fn messages_are_framed_and_sizes_bounded() {
        let body = r#"{"jsonrpc":"2.0","id":7,"method":"shutdown"}"#;
        let framed = format!("Content-Length: {}\r\n\r\n{body}", body.len());
        assert!(matches!(one(framed.as_bytes()), Incoming::Message(_)));
        // A size that would not fit in memory is refused without reading it, and the request's
        // id is kept for the answer.
        let huge = format!("Content-Length: 99999999999999\r\n\r\n{body}");
        match one(huge.as_bytes()) {
            // The input ends before the promised bytes: the client is gone.
            Incoming::End => {}
            _ => panic!("a truncated oversized body is the end of the input"),
        }
        let over = MAX_MESSAGE + 1;
        let mut bytes = format!("Content-Length: {over}\r\n\r\n{body}").into_bytes();
        bytes.resize(bytes.len() + over as usize - body.len(), b' ');
        match one(&bytes) {
            Incoming::Refused { id, why } => {
                assert_eq!(id, Some(RequestId::from(7)));
                assert!(why.contains("over the limit of 64 MiB"), "{why}");
            }
            _ => panic!("an oversized message is refused"),
        }
        match one(b"Content-Length: 5\r\n\r\nhello") {
            Incoming::Refused { id: None, why } => assert!(why.contains("not JSON-RPC"), "{why}"),
            _ => panic!("garbage is refused"),
        }
        assert!(
            read(&mut Cursor::new(vec![b'x'; 5000])).is_err(),
            "a header line without end"
        );
        assert!(read(&mut Cursor::new(b"Content-Length: -1\r\n\r\n".to_vec())).is_err());
        assert!(matches!(one(b""), Incoming::End));
    }

    #[test]
    fn a_request_id_is_read_from_the_start_of_a_body() {
        assert_eq!(request_id(br#"{"id": 12, "method""#), Some(RequestId::from(12)));
        assert_eq!(
            request_id(br#"{"jsonrpc":"2.0","id":"a-1","#),
            Some(RequestId::from("a-1".to_string()))
        );
        assert_eq!(request_id(br#"{"method":"textDocument/didChange","#), None);
        assert_eq!(request_id(br#"{"id":"a\"b"}"#), None);
    }
}
