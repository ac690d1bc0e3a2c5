//! Cancellation: Ctrl-C sets one process-wide flag; the episode loop, HTTP
//! waits and eval workers poll it, so an interrupted run ends within about
//! 50 ms with every record written.

use std::sync::atomic::{AtomicBool, Ordering};

static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Marks that the user interrupted (Ctrl-C): running episodes end as `interrupted`.
pub fn interrupt() {
    INTERRUPTED.store(true, Ordering::SeqCst);
}

/// True once the user interrupted.
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::SeqCst)
}
