//! Any OpenAI-compatible server over HTTP: `/completions` (the prompt is
//! continued up to the format's stop sequences), `/chat/completions` (the
//! prompt as messages; the first line of the reply is the completion), and
//! SayCan-style scoring (the log-likelihood of each candidate line, from
//! `echo` + `logprobs`).
//!
//! Requests retry with exponential backoff and jitter on 429 (honouring
//! Retry-After), 5xx, dropped connections, timeouts and malformed bodies, up
//! to the planner's `attempts`. Valid responses are cached. The API key is
//! read from the environment and only ever sent as a header.
//!
//! `base_url` may name several replicas of one model. Every client of the
//! same list in the process (one per eval worker) shares one [`Pool`]: a
//! request goes to the replica with the fewest requests out; an attempt
//! that fails (as above) is tried again at once on a replica this request
//! has not tried, and a replica that refuses connections, or fails
//! [`EJECT_AFTER`] attempts in a row, is taken out for
//! [`REPLICA_COOLDOWN`]. The cache key is the list's (sorted), never the
//! replica that answered.

use super::cache::{self, Cache};
use super::chat;
use super::{Completion, PlanRequest, Planner, PlannerError, PlannerOptions};
use crate::cancel::interrupted;
use crate::constrain::{Line, MAX_CHOICES, StepNames};
use crate::error::{Error, Result};
use crate::spec::types::{ApiMode, Constrain, PlannerSpec, SchemaStyle};
use rand::Rng;
use serde_json::{Value as Json, json};
use std::collections::HashMap;
use std::sync::atomic::{AtomicU32, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::{Duration, Instant};

/// Longest wait between two attempts.
const MAX_BACKOFF: Duration = Duration::from_secs(30);
/// Most stop sequences the OpenAI API takes.
const MAX_STOPS: usize = 4;

/// How long a replica taken out is left out (unless none is in).
pub const REPLICA_COOLDOWN: Duration = Duration::from_secs(10);
/// Failed attempts in a row that take a replica out (one that refuses
/// connections is out at once): a replica failing now and then still
/// serves, its failed requests answered by the others.
pub const EJECT_AFTER: u32 = 3;

/// The replicas of one model, shared by every client of the same list.
pub struct Pool {
    replicas: Vec<Replica>,
    /// Turns among replicas equally busy.
    turn: AtomicUsize,
}

struct Replica {
    base: String,
    outstanding: AtomicUsize,
    /// Failed attempts since its last answer.
    failures: AtomicU32,
    /// Out until then, after a failure.
    out_until: Mutex<Option<Instant>>,
}

/// A request out to a replica; counted until dropped.
struct Out<'a>(&'a Replica);

impl Drop for Out<'_> {
    fn drop(&mut self) {
        self.0.outstanding.fetch_sub(1, Ordering::SeqCst);
    }
}

impl Pool {
    /// The process's pool of these base URLs (made on first use).
    pub fn of(bases: &[String]) -> Arc<Pool> {
        static POOLS: OnceLock<Mutex<HashMap<Vec<String>, Arc<Pool>>>> = OnceLock::new();
        let mut pools = POOLS
            .get_or_init(Default::default)
            .lock()
            .unwrap_or_else(|e| e.into_inner());
        pools
            .entry(bases.to_vec())
            .or_insert_with(|| {
                Arc::new(Pool {
                    replicas: bases
                        .iter()
                        .map(|b| Replica {
                            base: b.clone(),
                            outstanding: AtomicUsize::new(0),
                            failures: AtomicU32::new(0),
                            out_until: Mutex::new(None),
                        })
                        .collect(),
                    turn: AtomicUsize::new(0),
                })
            })
            .clone()
    }

    fn out_until(&self, i: usize) -> Option<Instant> {
        *self.replicas[i]
            .out_until
            .lock()
            .unwrap_or_else(|e| e.into_inner())
    }

    fn is_in(&self, i: usize, now: Instant) -> bool {
        self.out_until(i).is_none_or(|t| t <= now)
    }

    /// The replica with the fewest requests out among those in that this
    /// request has not `tried` (else among those in; equally busy ones in
    /// turn); when all are out, the one back soonest.
    fn pick(&self, tried: &[usize]) -> usize {
        let now = Instant::now();
        let n = self.replicas.len();
        let start = self.turn.fetch_add(1, Ordering::Relaxed);
        let least = |fresh: bool| {
            (0..n)
                .map(|k| (start + k) % n)
                .filter(|&i| self.is_in(i, now) && !(fresh && tried.contains(&i)))
                .min_by_key(|&i| self.replicas[i].outstanding.load(Ordering::SeqCst))
        };
        least(true).or_else(|| least(false)).unwrap_or_else(|| {
            (0..n)
                .min_by_key(|&i| self.out_until(i).unwrap_or(now))
                .unwrap_or(0)
        })
    }

    fn take(&self, i: usize) -> Out<'_> {
        let r = &self.replicas[i];
        r.outstanding.fetch_add(1, Ordering::SeqCst);
        Out(r)
    }

    /// Counts a failed attempt of replica `i`, and takes it out for a
    /// while if it refused the connection or failed too often in a row.
    fn failed(&self, i: usize, refused: bool) {
        let r = &self.replicas[i];
        let n = r.failures.fetch_add(1, Ordering::SeqCst) + 1;
        if refused || n >= EJECT_AFTER {
            *r.out_until.lock().unwrap_or_else(|e| e.into_inner()) =
                Some(Instant::now() + REPLICA_COOLDOWN);
        }
    }

    fn answered(&self, i: usize) {
        self.replicas[i].failures.store(0, Ordering::SeqCst);
        *self.replicas[i]
            .out_until
            .lock()
            .unwrap_or_else(|e| e.into_inner()) = None;
    }

    /// Some replica this request has not `tried` is in.
    fn untried_in(&self, tried: &[usize]) -> bool {
        let now = Instant::now();
        (0..self.replicas.len()).any(|j| !tried.contains(&j) && self.is_in(j, now))
    }
}

/// The OpenAI-compatible planner.
pub struct OpenAi {
    agent: ureq::Agent,
    /// The replicas (one for a single server).
    pool: Arc<Pool>,
    /// What the cache key and messages name: the URL, or the replicas'
    /// URLs sorted and joined by commas.
    base: String,
    spec: PlannerSpec,
    key: Option<String>,
    cache: Option<Cache>,
    /// The server's echoed logprobs were checked for the one-token shift.
    echo_checked: bool,
}

/// Why one attempt failed, and whether to try again.
enum Failure {
    Retry(String, Option<Duration>),
    Fatal(String),
}

impl OpenAi {
    /// Builds the client; the base URL and the model must be known.
    pub fn new(spec: &PlannerSpec, options: &PlannerOptions) -> Result<OpenAi> {
        let bases: Vec<String> = spec
            .base_url
            .as_deref()
            .map(super::base_urls)
            .unwrap_or_default()
            .iter()
            .map(|b| b.trim_end_matches('/').to_string())
            .collect();
        if bases.is_empty() {
            return Err(Error::input(format!(
                "planner `{}` has no base URL: set `base_url` in the planner file, OPENAI_BASE_URL, or --base-url",
                spec.name
            )));
        }
        let mut sorted = bases.clone();
        sorted.sort();
        sorted.dedup();
        let base = sorted.join(",");
        if spec.model.is_none() {
            return Err(Error::input(format!(
                "planner `{}` has no model: set `model` in the planner file or --model",
                spec.name
            )));
        }
        let key_var = spec
            .api_key_env
            .clone()
            .unwrap_or_else(|| "OPENAI_API_KEY".into());
        let key = std::env::var(&key_var).ok().filter(|k| !k.is_empty());
        let agent = http_agent(spec.timeout_s);
        let cache = if options.no_cache {
            None
        } else {
            Some(Cache::open(
                &options
                    .cache_path
                    .clone()
                    .unwrap_or_else(cache::default_path),
            )?)
        };
        Ok(OpenAi {
            agent,
            pool: Pool::of(&sorted),
            base,
            spec: spec.clone(),
            key,
            cache,
            echo_checked: false,
        })
    }

    fn model(&self) -> &str {
        self.spec.model.as_deref().unwrap_or("")
    }

    /// One POST with retries and the cache; `check` validates the body.
    fn request(
        &self,
        endpoint: &str,
        body: &Json,
        check: &dyn Fn(&Json) -> std::result::Result<(), String>,
    ) -> std::result::Result<(Json, Completion), PlannerError> {
        let key = cache::key(&self.base, endpoint, body);
        if let Some(hit) = self.cache.as_ref().and_then(|c| c.get(&key))
            && let Ok(v) = serde_json::from_str::<Json>(&hit)
            && check(&v).is_ok()
        {
            return Ok((
                v,
                Completion {
                    cache_hits: 1,
                    ..Completion::default()
                },
            ));
        }
        // What errors say: the endpoint without credentials.
        let shown_of = |base: &str| format!("{}/{endpoint}", super::without_credentials(base));
        let mut shown = shown_of(&self.base);
        let mut last = String::new();
        let mut rng = rand::rng();
        let mut tried: Vec<usize> = vec![];
        for attempt in 1..=self.spec.attempts.max(1) {
            if interrupted() {
                return Err(PlannerError::Interrupted);
            }
            let i = self.pool.pick(&tried);
            tried.push(i);
            let replica = &self.pool.replicas[i].base;
            let url = format!("{replica}/{endpoint}");
            shown = shown_of(replica);
            let result = {
                let _out = self.pool.take(i);
                self.attempt(&url, body, check)
            };
            let wait = match result {
                Ok((v, text)) => {
                    self.pool.answered(i);
                    if let Some(c) = &self.cache {
                        c.put(&key, &text);
                    }
                    return Ok((
                        v,
                        Completion {
                            attempts: attempt,
                            calls: attempt,
                            ..Completion::default()
                        },
                    ));
                }
                Err(Failure::Fatal(message)) => {
                    return Err(PlannerError::Request {
                        url: shown,
                        message,
                    });
                }
                Err(Failure::Retry(why, after)) => {
                    self.pool.failed(i, why.starts_with(COULD_NOT_CONNECT));
                    last = why;
                    after
                }
            };
            if attempt == self.spec.attempts.max(1) {
                break;
            }
            // A replica this request has not tried is in: try it at once.
            if self.pool.untried_in(&tried) {
                continue;
            }
            let backoff = Duration::from_millis(
                self.spec
                    .backoff_ms
                    .saturating_mul(1 << (attempt - 1).min(16)),
            );
            let jittered = backoff.mul_f64(rng.random_range(0.5..1.5));
            let sleep = wait.unwrap_or(jittered).min(MAX_BACKOFF);
            let until = Instant::now() + sleep;
            while Instant::now() < until {
                if interrupted() {
                    return Err(PlannerError::Interrupted);
                }
                std::thread::sleep((until - Instant::now()).min(Duration::from_millis(50)));
            }
        }
        Err(PlannerError::Request {
            message: format!(
                "gave up after {} attempts; last error: {last}",
                self.spec.attempts.max(1)
            ),
            url: shown,
        })
    }

    /// One HTTP exchange on its own thread, so Ctrl-C does not wait for a slow server.
    fn exchange(&self, url: &str, body: &Json) -> std::result::Result<Exchanged, Failure> {
        let mut req = self.agent.post(url);
        if let Some(k) = &self.key {
            req = req.header("Authorization", format!("Bearer {k}"));
        }
        let body = body.clone();
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let result = req
                .send_json(&body)
                .map_err(|e| describe(&e))
                .and_then(|mut resp| {
                    let status = resp.status().as_u16();
                    let retry_after = resp
                        .headers()
                        .get("retry-after")
                        .and_then(|v| v.to_str().ok())
                        .and_then(|s| s.trim().parse::<f64>().ok())
                        .filter(|s| s.is_finite())
                        .map(|s| Duration::from_secs_f64(s.clamp(0.0, 3600.0)));
                    resp.body_mut()
                        .with_config()
                        .limit(MAX_BODY)
                        .read_to_string()
                        .map(|text| Exchanged {
                            status,
                            retry_after,
                            text,
                        })
                        .map_err(|e| format!("reading the body: {}", describe(&e)))
                });
            let _ = tx.send(result);
        });
        loop {
            match rx.recv_timeout(Duration::from_millis(50)) {
                Ok(r) => return r.map_err(|e| Failure::Retry(e, None)),
                Err(std::sync::mpsc::RecvTimeoutError::Timeout) if interrupted() => {
                    return Err(Failure::Fatal("interrupted".into()));
                }
                Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {}
                Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => {
                    return Err(Failure::Retry(
                        "the request thread ended without an answer".into(),
                        None,
                    ));
                }
            }
        }
    }

    fn attempt(
        &self,
        url: &str,
        body: &Json,
        check: &dyn Fn(&Json) -> std::result::Result<(), String>,
    ) -> std::result::Result<(Json, String), Failure> {
        let Exchanged {
            status,
            retry_after,
            text,
        } = self.exchange(url, body)?;
        if status == 429 {
            return Err(Failure::Retry(
                "HTTP 429 (rate limited)".into(),
                retry_after,
            ));
        }
        if status >= 500 {
            return Err(Failure::Retry(
                format!("HTTP {status}: {}", snippet(&text)),
                retry_after,
            ));
        }
        if !(200..300).contains(&status) {
            return Err(Failure::Fatal(format!("HTTP {status}: {}", snippet(&text))));
        }
        let v: Json = serde_json::from_str(&text)
            .map_err(|e| Failure::Retry(format!("malformed JSON body ({e})"), None))?;
        check(&v).map_err(|why| Failure::Retry(format!("malformed response: {why}"), None))?;
        Ok((v, text))
    }

    fn stops(&self, req: &PlanRequest) -> Vec<String> {
        req.stop.iter().take(MAX_STOPS).cloned().collect()
    }

    /// The log-likelihood of `option` after `prompt`, from echoed logprobs.
    fn score_one(
        &mut self,
        prompt: &str,
        option: &str,
    ) -> std::result::Result<(f64, Completion), PlannerError> {
        let body = json!({
            "model": self.model(),
            "prompt": format!("{prompt}{option}"),
            "max_tokens": self.spec.score_max_tokens,
            "temperature": 0.0,
            "echo": true,
            "logprobs": 1,
        });
        let (v, c) = self.request("completions", &body, &|v| logprobs(v).map(|_| ()))?;
        if !self.echo_checked {
            self.echo_checked = true;
            if echo_shifted(&v) == Some(true) {
                return Err(PlannerError::Server(format!(
                    "the server at {} echoes prompt logprobs shifted by one token (each token \
                     scored by the logits after it, llama-cpp-python issue #1983, for models \
                     without a BOS token), so SayCan scores would be meaningless; patch the \
                     server with scripts/llama_logprobs_patch.py (scripts/local-llm.sh does)",
                    super::without_credentials(&self.base)
                )));
            }
        }
        let (tokens, offsets) = logprobs(&v).map_err(PlannerError::Server)?;
        let start = prompt.chars().count();
        let end = start + option.chars().count();
        let mut total = 0.0;
        let mut counted = 0;
        for (lp, off) in tokens.iter().zip(&offsets) {
            if *off >= start && *off < end {
                total += lp.unwrap_or(0.0);
                counted += 1;
            }
        }
        if counted == 0 {
            return Err(PlannerError::Server(format!(
                "the server echoed no tokens for the option {option:?}"
            )));
        }
        Ok((total, c))
    }
}

/// Whether echoed logprobs are shifted by one token, read from the
/// `top_logprobs` of one response. A correct server gives at position i the
/// distribution of token i, so a well-predicted token is often the only entry
/// (the server always adds the token itself); a shifted one gives the
/// distribution of token i+1, which then often holds the next token instead.
/// `None` when there is too little evidence (no `top_logprobs`, a short text).
fn echo_shifted(v: &Json) -> Option<bool> {
    let lp = v["choices"].get(0).map(|c| &c["logprobs"])?;
    let tokens: Vec<&str> = lp["tokens"]
        .as_array()?
        .iter()
        .filter_map(|t| t.as_str())
        .collect();
    let top = lp["top_logprobs"].as_array()?;
    let (mut same, mut next) = (0usize, 0usize);
    for i in 1..tokens.len().min(top.len()) {
        let Some(entries) = top[i].as_object() else {
            continue;
        };
        if entries.len() == 1 && entries.contains_key(tokens[i]) {
            same += 1;
        }
        if let Some(n) = tokens.get(i + 1)
            && *n != tokens[i]
            && entries.contains_key(*n)
        {
            next += 1;
        }
    }
    // Measured on SmolLM2-135M with the kitchen prompt (384 tokens):
    // unpatched same 3 / next 243, patched same 244 / next 7.
    (same + next >= 20).then_some(next > 2 * same.max(1))
}

/// (token logprobs, text offsets) of `choices[0].logprobs`.
fn logprobs(v: &Json) -> std::result::Result<(Vec<Option<f64>>, Vec<usize>), String> {
    let lp = v["choices"]
        .get(0)
        .map(|c| &c["logprobs"])
        .ok_or("no `choices`")?;
    let tokens = lp["token_logprobs"]
        .as_array()
        .ok_or("no `logprobs.token_logprobs`")?;
    let offsets = lp["text_offset"]
        .as_array()
        .ok_or("no `logprobs.text_offset`")?;
    if tokens.len() != offsets.len() {
        return Err("`token_logprobs` and `text_offset` differ in length".into());
    }
    Ok((
        tokens.iter().map(|t| t.as_f64()).collect(),
        offsets
            .iter()
            .map(|o| o.as_u64().unwrap_or(0) as usize)
            .collect(),
    ))
}

/// A chat reply as the continuation of the prompt's last line. Chat models
/// tend to repeat the start of the line they were asked to finish ("Robot: 1.
/// find a coke" after "...Robot: 1."): the longest end of that line the reply
/// starts with is dropped, and a reply that starts a new word after a prompt
/// that does not end in a space gets one.
fn continuation(prompt: &str, reply: &str) -> String {
    let last = prompt.rsplit('\n').next().unwrap_or("").trim();
    let reply_start = reply.trim_start();
    let echoed = (0..last.len())
        .filter(|&i| last.is_char_boundary(i))
        .map(|i| &last[i..])
        .find(|end| end.len() >= 2 && reply_start.starts_with(end));
    let rest = match echoed {
        Some(end) => &reply_start[end.len()..],
        None => reply,
    };
    let needs_space = !prompt.ends_with(char::is_whitespace)
        && !rest.starts_with(char::is_whitespace)
        && !rest.is_empty();
    if needs_space {
        format!(" {rest}")
    } else {
        rest.to_string()
    }
}

/// What one HTTP exchange returned.
struct Exchanged {
    status: u16,
    retry_after: Option<Duration>,
    text: String,
}

/// Largest response body read, bytes (a scoring echo of a long prompt is
/// well under a megabyte).
const MAX_BODY: u64 = 64 << 20;

/// The HTTP agent: the whole exchange bounded by the planner's timeout, the
/// connection by at most 10 s; statuses are answers, not errors; TLS by
/// rustls with the ring provider (no C toolchain beyond ring's own).
fn http_agent(timeout_s: f64) -> ureq::Agent {
    // rustls deprecates its ring provider for lacking post-quantum key
    // exchange; aws-lc-rs has it but builds aws-lc-sys from C (cmake, about
    // two minutes of a fresh build on 2 cores). Classical TLS 1.2/1.3 to an
    // LLM endpoint is what every client of these servers uses today.
    #[allow(deprecated)]
    let tls = ureq::tls::TlsConfig::builder()
        .unversioned_rustls_crypto_provider(std::sync::Arc::new(
            rustls::crypto::ring::default_provider(),
        ))
        .build();
    ureq::Agent::config_builder()
        .timeout_global(Some(seconds(timeout_s)))
        .timeout_connect(Some(seconds(timeout_s.min(10.0))))
        .http_status_as_error(false)
        .tls_config(tls)
        .build()
        .into()
}

/// A duration of `s` seconds, within 1 ms and a day (check refuses others;
/// this keeps a hand-built spec from panicking).
fn seconds(s: f64) -> Duration {
    Duration::try_from_secs_f64(s.clamp(0.001, 86_400.0)).unwrap_or(Duration::from_secs(86_400))
}

/// What a failed connection is called (a replica that refuses is out at once).
const COULD_NOT_CONNECT: &str = "could not connect";

fn describe(e: &ureq::Error) -> String {
    match e {
        ureq::Error::Timeout(_) => "timed out".into(),
        ureq::Error::ConnectionFailed | ureq::Error::HostNotFound => COULD_NOT_CONNECT.into(),
        ureq::Error::Io(io) if io.kind() == std::io::ErrorKind::ConnectionRefused => {
            COULD_NOT_CONNECT.into()
        }
        other => {
            let mut s = other.to_string();
            let mut src = std::error::Error::source(other);
            while let Some(inner) = src {
                s.push_str(&format!(": {inner}"));
                src = inner.source();
            }
            s
        }
    }
}

fn snippet(s: &str) -> String {
    let t: String = s.chars().take(200).collect();
    t.replace('\n', " ")
}

fn text_of(v: &Json, chat: bool) -> std::result::Result<String, String> {
    let c = v["choices"].get(0).ok_or("empty `choices`")?;
    let t = if chat {
        &c["message"]["content"]
    } else {
        &c["text"]
    };
    t.as_str().map(str::to_string).ok_or_else(|| {
        if chat {
            "no `choices[0].message.content`".into()
        } else {
            "no `choices[0].text`".into()
        }
    })
}

impl OpenAi {
    /// The request for a generated line: the prompt (or its messages), the
    /// sampling settings, and the constraint of the line, if any.
    fn body(
        &self,
        req: &PlanRequest,
        line: Option<&Line>,
    ) -> std::result::Result<Json, PlannerError> {
        let mut body = json!({
            "model": self.model(),
            "max_tokens": self.spec.max_tokens,
            "temperature": self.spec.temperature,
            "stop": self.stops(req),
        });
        if self.spec.mode == ApiMode::Chat {
            body["messages"] = chat::messages(&self.spec, req).into();
        } else {
            body["prompt"] = req.prompt.into();
        }
        let Some(line) = line else {
            return Ok(body);
        };
        let field = self
            .spec
            .constrain_field
            .clone()
            .unwrap_or_else(|| self.spec.constrain.default_field().to_string());
        body[field.as_str()] = match self.spec.constrain {
            Constrain::None => return Ok(body),
            Constrain::Grammar => line.gbnf().into(),
            Constrain::Regex => line.regex().into(),
            Constrain::Choice => line.choices().map(Json::from).ok_or_else(|| {
                PlannerError::Unsupported(format!(
                    "`constrain: choice` needs a finite line, and this one has free text or more than {MAX_CHOICES} alternatives: use `grammar` or `regex`"
                ))
            })?,
            Constrain::JsonSchema if field == "response_format" => match self.spec.schema_style {
                SchemaStyle::Openai => json!({
                    "type": "json_schema",
                    "json_schema": {"name": "line", "strict": true, "schema": line.json_schema()},
                }),
                SchemaStyle::LlamaCpp => json!({"type": "json_object", "schema": line.json_schema()}),
            },
            Constrain::JsonSchema => line.json_schema(),
        };
        // A JSON reply may span lines: stop strings would cut it.
        if self.spec.constrain == Constrain::JsonSchema
            && let Some(o) = body.as_object_mut()
        {
            o.remove("stop");
        }
        Ok(body)
    }
}

impl Planner for OpenAi {
    fn complete(&mut self, req: &PlanRequest) -> std::result::Result<Completion, PlannerError> {
        let chat = self.spec.mode == ApiMode::Chat;
        let line = (!self.spec.constrain.is_none())
            .then(|| Line::of(req.task, req.kind, req.suffixes, &StepNames::now(req.env)));
        let body = self.body(req, line.as_ref())?;
        let endpoint = if chat {
            "chat/completions"
        } else {
            "completions"
        };
        let (v, mut c) = self.request(endpoint, &body, &|v| text_of(v, chat).map(|_| ()))?;
        let text = text_of(&v, chat).map_err(PlannerError::Server)?;
        c.text = match (&line, self.spec.constrain) {
            (Some(line), Constrain::JsonSchema) => {
                let object: Json = serde_json::from_str(text.trim()).map_err(|e| {
                    PlannerError::Server(format!(
                        "the reply is not the JSON the schema asks for ({e}): {}",
                        snippet(&text)
                    ))
                })?;
                line.render_json(req.task, &object).map_err(|e| {
                    PlannerError::Server(format!(
                        "the reply's JSON does not make a line ({e}): {}",
                        snippet(&text)
                    ))
                })?
            }
            (Some(_), _) => text.lines().next().unwrap_or("").to_string(),
            (None, _) if chat => {
                let first = text.lines().find(|l| !l.trim().is_empty()).unwrap_or("");
                continuation(req.prompt, first)
            }
            (None, _) => text,
        };
        // Servers honour at most four stop strings (some none): cut here too.
        if let Some(cut) = req
            .stop
            .iter()
            .filter_map(|s| c.text.find(s.as_str()))
            .min()
        {
            c.text.truncate(cut);
        }
        Ok(c)
    }

    fn score(
        &mut self,
        req: &PlanRequest,
        options: &[String],
    ) -> std::result::Result<(Vec<f64>, Completion), PlannerError> {
        let mut scores = vec![];
        let mut total = Completion::default();
        for o in options {
            let (s, c) = self.score_one(req.prompt, o)?;
            scores.push(s);
            total.attempts += c.attempts;
            total.calls += c.calls;
            total.cache_hits += c.cache_hits;
        }
        Ok((scores, total))
    }

    fn scoring(&self) -> bool {
        self.spec.scoring
    }
}

#[cfg(test)]
mod tests {
    use super::{continuation, echo_shifted};

    #[test]
    fn a_chat_reply_continues_the_line() {
        let p = "Human: pick up the coke\nRobot: 1.";
        assert_eq!(continuation(p, "Robot: 1. find a coke"), " find a coke");
        assert_eq!(continuation(p, "1. find a coke"), " find a coke");
        assert_eq!(continuation(p, "find a coke"), " find a coke");
        assert_eq!(continuation(p, " find a coke"), " find a coke");
        assert_eq!(
            continuation("Robot action:", "Robot action: Pick the red block"),
            " Pick the red block"
        );
        assert_eq!(continuation("Robot: ", "done."), "done.");
        assert_eq!(continuation(p, ""), "");
    }
    use serde_json::{Value as Json, json};

    /// An echo response over `text`'s words, with each position's top entries
    /// holding the word at `i + shift` (0: correct, 1: shifted by one).
    fn echo(words: &[&str], shift: usize) -> Json {
        let top: Vec<Json> = (0..words.len())
            .map(|i| {
                let mut m = serde_json::Map::new();
                if let Some(w) = words.get(i + shift) {
                    m.insert(w.to_string(), json!(-0.1));
                }
                m.insert(words[i].to_string(), json!(-2.0));
                Json::Object(m)
            })
            .collect();
        json!({"choices": [{"logprobs": {"tokens": words, "top_logprobs": top}}]})
    }

    #[test]
    fn a_shifted_echo_is_told_from_a_correct_one() {
        let words: Vec<String> = (0..40).map(|i| format!(" w{i}")).collect();
        let words: Vec<&str> = words.iter().map(String::as_str).collect();
        assert_eq!(echo_shifted(&echo(&words, 0)), Some(false));
        assert_eq!(echo_shifted(&echo(&words, 1)), Some(true));
        // Too short, or no top entries: no verdict.
        assert_eq!(echo_shifted(&echo(&words[..5], 1)), None);
        let bare = json!({"choices": [{"logprobs": {"tokens": words, "top_logprobs": null}}]});
        assert_eq!(echo_shifted(&bare), None);
    }
}
