//! Text in and out: patterns that render and parse, compiled formats and
//! their layout, parsing whole transcripts, and minijinja templates.

pub mod format;
pub mod parse;
pub mod pattern;
pub mod template;

use minijinja::{AutoEscape, Environment, UndefinedBehavior};

/// A minijinja environment for prompt and instruction templates: strict
/// undefined variables, no HTML escaping, trailing newlines kept.
pub fn template_env() -> Environment<'static> {
    let mut env = Environment::new();
    env.set_undefined_behavior(UndefinedBehavior::Strict);
    env.set_auto_escape_callback(|_| AutoEscape::None);
    if let Ok(syntax) = minijinja::syntax::SyntaxConfig::builder()
        .keep_trailing_newline(true)
        .build()
    {
        env.set_syntax(syntax);
    }
    env
}

/// Variables a template uses that it does not define itself, or its syntax error
/// as (message, byte range).
pub fn template_variables(
    src: &str,
) -> Result<Vec<String>, (String, Option<std::ops::Range<usize>>)> {
    let env = template_env();
    let t = env
        .template_from_str(src)
        .map_err(|e| (e.detail().unwrap_or("syntax error").to_string(), e.range()))?;
    let mut vars: Vec<String> = t.undeclared_variables(false).into_iter().collect();
    vars.sort();
    Ok(vars)
}
