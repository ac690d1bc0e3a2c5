//! An OpenAI-compatible server on loopback for tests and benchmarks. It
//! answers from a script, one reply per request, and can misbehave on
//! purpose: rate limits, server errors, stalls, dropped connections,
//! truncated bodies.

#![allow(dead_code)]

use serde_json::{Value, json};
use std::collections::VecDeque;
use std::io::{BufRead, BufReader, Read, Write};
use std::net::{TcpListener, TcpStream};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// One scripted reply.
#[derive(Clone, Debug)]
pub enum Reply {
    /// 200 with a completion's text (or, for chat requests, message content).
    Text(String),
    /// 200 with this JSON body.
    Json(Value),
    /// A status code with an optional Retry-After (seconds).
    Status(u16, Option<String>),
    /// Wait this long before answering with the next reply.
    Stall(Duration, Box<Reply>),
    /// Work this long, one request at a time (a server with room for one:
    /// the others queue), then answer with the next reply.
    Busy(Duration, Box<Reply>),
    /// The first, third, fifth... request get the first reply; the others
    /// the second.
    Alternate(Box<Reply>, Box<Reply>),
    /// Close the connection without answering.
    Drop,
    /// Send the headers and half of a JSON body, then close.
    Truncated,
    /// Answer scoring requests: the option's logprob from this table, keyed by the option text.
    Scores(Vec<(String, f64)>),
}

/// A request the server saw.
#[derive(Clone, Debug)]
pub struct Seen {
    /// The path.
    pub path: String,
    /// The Authorization header, if any.
    pub auth: Option<String>,
    /// The JSON body.
    pub body: Value,
}

/// A running server.
pub struct Server {
    /// `http://127.0.0.1:PORT/v1`.
    pub base_url: String,
    script: Arc<Mutex<VecDeque<Reply>>>,
    fallback: Arc<Mutex<Option<Reply>>>,
    /// Every request, in arrival order.
    pub seen: Arc<Mutex<Vec<Seen>>>,
    /// Statuses sent that were not 200, and dropped connections.
    pub failed: Arc<Mutex<usize>>,
}

impl Server {
    /// Starts a server with a script; `fallback` answers once the script is used up.
    pub fn start(script: Vec<Reply>, fallback: Option<Reply>) -> Server {
        let listener = TcpListener::bind("127.0.0.1:0").expect("bind loopback");
        let port = listener.local_addr().expect("addr").port();
        let script = Arc::new(Mutex::new(VecDeque::from(script)));
        let fallback = Arc::new(Mutex::new(fallback));
        let seen = Arc::new(Mutex::new(vec![]));
        let failed = Arc::new(Mutex::new(0));
        let busy = Arc::new(Mutex::new(()));
        let (s, f, v, x) = (
            script.clone(),
            fallback.clone(),
            seen.clone(),
            failed.clone(),
        );
        std::thread::spawn(move || {
            for conn in listener.incoming() {
                let Ok(conn) = conn else { continue };
                let (s, f, v, x, b) = (s.clone(), f.clone(), v.clone(), x.clone(), busy.clone());
                std::thread::spawn(move || handle(conn, s, f, v, x, b));
            }
        });
        Server {
            base_url: format!("http://127.0.0.1:{port}/v1"),
            script,
            fallback,
            seen,
            failed,
        }
    }

    /// Requests seen so far.
    pub fn requests(&self) -> usize {
        self.seen.lock().expect("lock").len()
    }

    /// Requests answered with an error status or dropped so far.
    pub fn failures(&self) -> usize {
        *self.failed.lock().expect("lock")
    }
}

fn handle(
    mut conn: TcpStream,
    script: Arc<Mutex<VecDeque<Reply>>>,
    fallback: Arc<Mutex<Option<Reply>>>,
    seen: Arc<Mutex<Vec<Seen>>>,
    failed: Arc<Mutex<usize>>,
    busy: Arc<Mutex<()>>,
) {
    let mut reader = BufReader::new(conn.try_clone().expect("clone"));
    let mut line = String::new();
    if reader.read_line(&mut line).unwrap_or(0) == 0 {
        return;
    }
    let path = line.split_whitespace().nth(1).unwrap_or("").to_string();
    let mut len = 0usize;
    let mut auth = None;
    loop {
        let mut h = String::new();
        if reader.read_line(&mut h).unwrap_or(0) == 0 || h == "\r\n" {
            break;
        }
        let lower = h.to_ascii_lowercase();
        if let Some(v) = lower.strip_prefix("content-length:") {
            len = v.trim().parse().unwrap_or(0);
        }
        if lower.starts_with("authorization:") {
            auth = Some(h["authorization:".len()..].trim().to_string());
        }
    }
    let mut body = vec![0u8; len];
    let _ = reader.read_exact(&mut body);
    let body: Value = serde_json::from_slice(&body).unwrap_or(Value::Null);
    let n = {
        let mut seen = seen.lock().expect("lock");
        seen.push(Seen {
            path: path.clone(),
            auth,
            body: body.clone(),
        });
        seen.len()
    };
    let mut reply = script
        .lock()
        .expect("lock")
        .pop_front()
        .or_else(|| fallback.lock().expect("lock").clone())
        .unwrap_or(Reply::Status(500, None));
    let reply = loop {
        reply = match reply {
            Reply::Stall(d, next) => {
                std::thread::sleep(d);
                *next
            }
            Reply::Busy(d, next) => {
                let _one_at_a_time = busy.lock().unwrap_or_else(|e| e.into_inner());
                std::thread::sleep(d);
                *next
            }
            Reply::Alternate(a, b) => {
                if n % 2 == 1 {
                    *a
                } else {
                    *b
                }
            }
            other => break other,
        };
    };
    if matches!(reply, Reply::Drop) || matches!(reply, Reply::Status(c, _) if c != 200) {
        *failed.lock().expect("lock") += 1;
    }
    let chat = path.ends_with("/chat/completions");
    let send = |conn: &mut TcpStream, status: u16, extra: &str, body: &str| {
        let _ = write!(
            conn,
            "HTTP/1.1 {status} X\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n{extra}\r\n{body}",
            body.len()
        );
        let _ = conn.flush();
    };
    match reply {
        Reply::Text(t) => {
            let v = if chat {
                json!({"choices": [{"index": 0, "message": {"role": "assistant", "content": t}}]})
            } else {
                json!({"choices": [{"index": 0, "text": t}]})
            };
            send(&mut conn, 200, "", &v.to_string());
        }
        Reply::Json(v) => send(&mut conn, 200, "", &v.to_string()),
        Reply::Status(code, retry) => {
            let extra = retry
                .map(|r| format!("Retry-After: {r}\r\n"))
                .unwrap_or_default();
            send(
                &mut conn,
                code,
                &extra,
                "{\"error\": {\"message\": \"scripted failure\"}}",
            );
        }
        Reply::Drop => {}
        Reply::Truncated => {
            let full = json!({"choices": [{"index": 0, "text": " never complete"}]}).to_string();
            let _ = write!(
                conn,
                "HTTP/1.1 200 OK\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{}",
                full.len(),
                &full[..full.len() / 2]
            );
            let _ = conn.flush();
        }
        Reply::Scores(table) => {
            // Characters are tokens. The tail of the prompt that matches a table
            // entry shares that entry's logprob; other characters cost -1 each.
            let prompt = body["prompt"].as_str().unwrap_or("");
            let chars: Vec<char> = prompt.chars().collect();
            let (option_len, lp) = table
                .iter()
                .find(|(o, _)| prompt.ends_with(o.as_str()))
                .map(|(o, s)| (o.chars().count(), *s))
                .unwrap_or((0, 0.0));
            let tail = chars.len().saturating_sub(80);
            let mut tokens = vec![Value::from(chars[..tail].iter().collect::<String>())];
            let mut lps = vec![Value::Null];
            let mut offsets = vec![Value::from(0)];
            for (i, c) in chars.iter().enumerate().skip(tail) {
                tokens.push(Value::from(c.to_string()));
                let in_option = i >= chars.len() - option_len;
                lps.push(Value::from(if in_option {
                    lp / option_len as f64
                } else {
                    -1.0
                }));
                offsets.push(Value::from(i));
            }
            // The generated token, which a client asking for max_tokens >= 1 must drop.
            tokens.push(Value::from("X"));
            lps.push(Value::from(-0.1));
            offsets.push(Value::from(chars.len()));
            let v = json!({"choices": [{"index": 0, "text": format!("{prompt}X"), "logprobs": {
                "tokens": tokens, "token_logprobs": lps, "text_offset": offsets, "top_logprobs": null
            }}]});
            send(&mut conn, 200, "", &v.to_string());
        }
        Reply::Stall(..) | Reply::Busy(..) | Reply::Alternate(..) => {}
    }
    std::thread::sleep(Duration::from_millis(5));
}
