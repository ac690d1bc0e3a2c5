//! Plain text in a format -> episodes of typed events. The inverse of
//! rendering: rendering the result gives the text back byte for byte,
//! including layout the format would not produce (recorded as gaps).

use super::format::{Format, TextBuilder};
use crate::record::{Event, Source, UNPARSED};

/// An episode recovered from text.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ParsedEpisode {
    /// Its events.
    pub events: Vec<Event>,
    /// Its framing in the file (path left empty).
    pub source: Source,
}

/// The result of parsing a text file.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ParsedText {
    /// Episodes, in order.
    pub episodes: Vec<ParsedEpisode>,
    /// 1-based numbers of lines no pattern matched (kept as `unparsed` events).
    pub unparsed: Vec<usize>,
}

struct State<'f> {
    fmt: &'f Format,
    episodes: Vec<ParsedEpisode>,
    cur: Option<(ParsedEpisode, TextBuilder<'f>)>,
    step: u32,
}

impl<'f> State<'f> {
    fn close(&mut self, trailing: u32) {
        if let Some((mut ep, tb)) = self.cur.take() {
            if trailing != tb.default_trailing() {
                ep.source.trailing_blank = Some(trailing);
            }
            self.episodes.push(ep);
        }
    }

    fn open(&mut self, separator: bool, leading_blank: u32, prologue: bool) {
        self.step = 0;
        let source = Source {
            separator,
            leading_blank,
            prologue,
            ..Source::default()
        };
        self.cur = Some((
            ParsedEpisode {
                events: vec![],
                source,
            },
            TextBuilder::new(self.fmt),
        ));
    }

    fn push(&mut self, mut ev: Event, gap: u32) {
        if self.cur.is_none() {
            self.open(false, 0, false);
        }
        if self.fmt.is(self.fmt.roles.action, &ev.kind) {
            self.step += 1;
        }
        ev.step = self.step;
        if let Some((ep, tb)) = self.cur.as_mut() {
            let layout = self.fmt.layout(&ev.kind);
            if !layout.inline && gap != tb.default_gap(layout) {
                ev.gap = Some(gap);
            }
            let text = self.fmt.event_text(&ev).unwrap_or_default();
            tb.push_text(layout, &text, ev.gap);
            ev.text = text;
            ep.events.push(ev);
        }
    }
}

/// Parses a whole text file into episodes.
pub fn parse_text(fmt: &Format, text: &str) -> ParsedText {
    let mut st = State {
        fmt,
        episodes: vec![],
        cur: None,
        step: 0,
    };
    let mut unparsed = vec![];
    let mut pos = 0usize;
    let mut prologue = false;
    if let Some(p) = &fmt.prologue
        && !p.is_empty()
        && text.starts_with(p.as_str())
    {
        pos = p.len();
        prologue = true;
    }
    let had_prologue = prologue;
    let mut blank = 0u32;
    let mut dangling_separator = false;
    let newlines: Vec<usize> = text.match_indices('\n').map(|(i, _)| i).collect();
    let line_no = |pos: usize| newlines.partition_point(|&n| n < pos) + 1;
    while pos < text.len() {
        let rest = &text[pos..];
        let line_end = rest.find('\n').unwrap_or(rest.len());
        let line = &rest[..line_end];
        let after_line = pos + line_end + usize::from(line_end < rest.len());
        if line.is_empty() {
            blank += 1;
            pos = after_line;
            continue;
        }
        if fmt.separator.as_deref() == Some(line) {
            let first = st.episodes.is_empty() && st.cur.is_none();
            st.close(blank);
            st.open(true, if first { blank } else { 0 }, prologue && first);
            dangling_separator = true;
            blank = 0;
            pos = after_line;
            continue;
        }
        // One physical line: a line event, maybe continued by further line events, then inline events.
        let mut at = pos;
        let mut first_on_line = true;
        loop {
            let rest = &text[at..];
            let Some(m) = fmt.match_line(rest) else {
                let end = rest.find('\n').unwrap_or(rest.len());
                unparsed.push(line_no(at));
                let mut data = serde_json::Map::new();
                data.insert("line".into(), rest[..end].to_string().into());
                let ev = Event {
                    kind: UNPARSED.into(),
                    data,
                    ..Event::default()
                };
                start_episode_if_needed(&mut st, prologue);
                st.push(ev, if first_on_line { blank } else { 0 });
                at += end;
                break;
            };
            let kind = &fmt.kinds[m.matched.kind];
            let starts = fmt.episode_start == Some(m.matched.kind);
            if starts && st.cur.as_ref().is_some_and(|(ep, _)| !ep.events.is_empty()) {
                st.close(blank);
                st.open(false, 0, false);
                blank = 0;
            }
            start_episode_if_needed(&mut st, prologue);
            st.push(
                event_of(fmt, &m.matched),
                if first_on_line { blank } else { 0 },
            );
            dangling_separator = false;
            first_on_line = false;
            at += m.len;
            if kind.layout.continues {
                continue;
            }
            // Inline events up to the end of the line.
            let mut left = m.tail;
            while left > 0 {
                match fmt.match_inline(&text[at..]) {
                    Some(im) if im.len > 0 => {
                        st.push(event_of(fmt, &im.matched), 0);
                        at += im.len;
                        left = left.saturating_sub(im.len);
                    }
                    _ => break,
                }
            }
            break;
        }
        blank = 0;
        prologue = false;
        pos = at;
        if pos < text.len() && text.as_bytes()[pos] == b'\n' {
            pos += 1;
        } else if pos < text.len() {
            // Defensive: text the matchers left on this line is kept, never dropped.
            let end = text[pos..]
                .find('\n')
                .map(|e| pos + e)
                .unwrap_or(text.len());
            unparsed.push(line_no(pos));
            let mut data = serde_json::Map::new();
            data.insert("line".into(), text[pos..end].to_string().into());
            st.push(
                Event {
                    kind: UNPARSED.into(),
                    data,
                    ..Event::default()
                },
                0,
            );
            pos = (end + 1).min(text.len());
        }
    }
    // A separator with nothing after it closes the file.
    if dangling_separator
        && blank == 0
        && !st.episodes.is_empty()
        && let Some((ep, _)) = st.cur.as_ref()
        && ep.events.is_empty()
    {
        st.cur = None;
        if let Some(last) = st.episodes.last_mut() {
            last.source.trailing_separator = true;
        }
    }
    // Blank lines (or a bare prologue) with no episode to hold them get an empty one.
    if st.cur.is_none() && (blank > 0 || (had_prologue && st.episodes.is_empty())) {
        let first = st.episodes.is_empty();
        st.open(false, 0, had_prologue && first);
    }
    st.close(blank);
    if !text.is_empty()
        && !text.ends_with('\n')
        && let Some(last) = st.episodes.last_mut()
    {
        last.source.no_final_newline = true;
    }
    for (i, ep) in st.episodes.iter_mut().enumerate() {
        ep.source.index = i;
    }
    ParsedText {
        episodes: st.episodes,
        unparsed,
    }
}

fn start_episode_if_needed(st: &mut State, prologue: bool) {
    if st.cur.is_none() {
        let first = st.episodes.is_empty();
        st.open(false, 0, prologue && first);
    }
}

fn event_of(fmt: &Format, m: &super::format::Matched) -> Event {
    let k = &fmt.kinds[m.kind];
    Event {
        kind: k.name.clone(),
        form: if k.single {
            None
        } else {
            Some(k.forms[m.form].name.clone())
        },
        data: m.data.clone(),
        ..Event::default()
    }
}

/// Renders episodes back into the text of one file.
pub fn render_text(fmt: &Format, episodes: &[(&[Event], &Source)]) -> Result<String, String> {
    let mut out = String::new();
    for (i, (events, src)) in episodes.iter().enumerate() {
        if i == 0 && src.prologue {
            out.push_str(fmt.prologue.as_deref().unwrap_or(""));
        }
        out.push_str(&"\n".repeat(src.leading_blank as usize));
        if src.separator {
            out.push_str(fmt.separator.as_deref().unwrap_or(""));
            out.push('\n');
        }
        let mut tb = TextBuilder::new(fmt);
        for ev in events.iter() {
            tb.push(ev).map_err(|e| format!("episode {}: {e}", i + 1))?;
        }
        out.push_str(&tb.text);
        out.push_str(&tb.end(src.trailing_blank));
        if src.trailing_separator {
            out.push_str(fmt.separator.as_deref().unwrap_or(""));
            out.push('\n');
        }
    }
    // Parsing treats a last line without its newline like one with it.
    if episodes.last().is_some_and(|(_, s)| s.no_final_newline) {
        out.pop();
    }
    Ok(out)
}
