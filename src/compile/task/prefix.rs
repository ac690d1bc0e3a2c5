//! The few-shot prefix as a suite variant's feedback shows it: a variant
//! that changes the feedback channels gets the prefix without the lines of
//! the channels it turns off, so the examples show the feedback the episode
//! will get (a no-feedback condition sees no `[success: ...]` in its
//! examples).

use crate::env::{HUMAN_CHANNEL, Vocab, channel_fields};
use crate::prompt::format::Format;
use crate::prompt::parse::{parse_text, render_text};
use crate::record::Event;

/// The prefix with every event of a kind whose channel is off removed, or
/// the prefix as written when there is none. A kind belongs to a channel
/// when it has the channel's name (`feedback success` writes the kind
/// `success`); the human's answers and remarks belong to `human`.
pub(super) fn for_feedback(fmt: &Format, vocab: &Vocab, on: &[String]) -> Result<String, String> {
    let is_on = |c: &str| on.iter().any(|f| f == c);
    let off: Vec<&str> = fmt
        .kinds
        .iter()
        .enumerate()
        .filter(|&(i, k)| {
            let channel_off = channel_fields(vocab, &k.name).is_some() && !is_on(&k.name);
            let human_kind = [fmt.roles.answer, fmt.roles.interjection].contains(&Some(i));
            channel_off || (human_kind && !is_on(HUMAN_CHANNEL))
        })
        .map(|(_, k)| k.name.as_str())
        .collect();
    if off.is_empty() || fmt.prefix.is_empty() {
        return Ok(fmt.prefix.clone());
    }
    let parsed = parse_text(fmt, &fmt.prefix);
    let mut removed = false;
    let episodes: Vec<(Vec<Event>, _)> = parsed
        .episodes
        .into_iter()
        .map(|ep| {
            let mut kept: Vec<Event> = vec![];
            let mut gap = None;
            for mut ev in ep.events {
                if off.contains(&ev.kind.as_str()) {
                    removed = true;
                    // Blank lines written before a removed line stay.
                    gap = gap.or(ev.gap);
                    continue;
                }
                ev.gap = ev.gap.or(gap.take());
                kept.push(ev);
            }
            (kept, ep.source)
        })
        .collect();
    if !removed {
        return Ok(fmt.prefix.clone());
    }
    let refs: Vec<(&[Event], _)> = episodes.iter().map(|(e, s)| (e.as_slice(), s)).collect();
    render_text(fmt, &refs)
}
