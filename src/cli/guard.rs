//! Limits a user can set on any long computation: `--timeout SECONDS` (every
//! subcommand that can run long), and `--max-dofs N` (those that read a model). The library is a pure function with no I/O, so the work
//! runs on a worker thread while this thread waits with a deadline; when it
//! passes, the process ends with a clear message (exit 2) and the worker is
//! abandoned with it. Ctrl-C is handled in `main` (exit 130).

use std::sync::mpsc;
use std::time::Duration;

use super::InputError;
use aeropoly::model::{LoadOptions, MAX_DOFS};

/// The worker's stack: deep but bounded recursion must not overflow it.
const WORKER_STACK: usize = 64 << 20;

/// Limits shared by the subcommands that analyse models.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct Limits {
    /// Stop with an error (exit 2) if the work takes longer than this many seconds.
    #[arg(long, value_name = "SECONDS", value_parser = parse_seconds)]
    pub timeout: Option<f64>,
    /// Accept models with up to this many dofs (default 2000).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    pub max_dofs: Option<u64>,
}

/// `--timeout SECONDS` alone, for the subcommands that read no model.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct Timeout {
    /// Stop with an error (exit 2) if the work takes longer than this many seconds.
    #[arg(long, value_name = "SECONDS", value_parser = parse_seconds)]
    pub timeout: Option<f64>,
}

impl Timeout {
    /// Runs `work` on a worker thread, waiting at most `--timeout` seconds.
    pub fn run<T: Send + 'static>(
        &self,
        work: impl FnOnce() -> Result<T, InputError> + Send + 'static,
    ) -> Result<T, InputError> {
        Limits {
            timeout: self.timeout,
            max_dofs: None,
        }
        .run(work)
    }
}

/// Parses `--timeout SECONDS` (a positive finite number).
pub fn parse_seconds(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(x) if x.is_finite() && x > 0.0 => Ok(x),
        _ => Err(format!("`{s}` is not a positive number of seconds")),
    }
}

impl Limits {
    /// Loader options with these limits and the given `--set` bindings.
    pub fn load_options(&self, overrides: Vec<(String, aeropoly::domain::Q)>) -> LoadOptions {
        LoadOptions {
            overrides,
            max_dofs: self
                .max_dofs
                .map_or(MAX_DOFS, |n| usize::try_from(n).unwrap_or(usize::MAX)),
        }
    }

    /// Runs `work` on a worker thread, waiting at most `--timeout` seconds.
    /// A panic in the worker is re-raised here (an internal error, exit 1).
    pub fn run<T: Send + 'static>(
        &self,
        work: impl FnOnce() -> Result<T, InputError> + Send + 'static,
    ) -> Result<T, InputError> {
        let (tx, rx) = mpsc::channel();
        std::thread::Builder::new()
            .name("aeropoly-worker".into())
            .stack_size(WORKER_STACK)
            .spawn(move || {
                let _ = tx.send(work());
            })
            .map_err(|e| InputError(format!("cannot start the worker thread: {e}")))?;
        // A timeout too long for a `Duration` is no limit at all.
        match self
            .timeout
            .and_then(|secs| Some((secs, Duration::try_from_secs_f64(secs).ok()?)))
        {
            Some((secs, limit)) => match rx.recv_timeout(limit) {
                Ok(r) => r,
                Err(mpsc::RecvTimeoutError::Timeout) => Err(InputError(format!(
                    "the computation did not finish within {secs} s (--timeout {secs}); stopped. \
                         Try a smaller model, bind free symbols with --set, or raise --timeout"
                ))),
                Err(mpsc::RecvTimeoutError::Disconnected) => worker_panicked(),
            },
            None => rx.recv().unwrap_or_else(|_| worker_panicked()),
        }
    }
}

fn worker_panicked() -> ! {
    // The panic hook has already printed the worker's message.
    std::panic::resume_unwind(Box::new("the worker thread panicked"))
}
