//! How many threads softgl uses — `SOFTGL_THREADS` (default: the machine's cores) — and the
//! persistent worker threads that take T&L off the application's thread. The results never
//! depend on the thread count (see `raster::queue` and `pipeline::deferred`).

use std::collections::VecDeque;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::mpsc::{channel, Receiver};
use std::sync::{Arc, Condvar, Mutex, OnceLock};
use std::thread::JoinHandle;

pub fn configured_threads() -> usize {
    static N: OnceLock<usize> = OnceLock::new();
    *N.get_or_init(|| {
        std::env::var("SOFTGL_THREADS")
            .ok()
            .and_then(|v| v.trim().parse::<usize>().ok())
            .filter(|&n| n >= 1)
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
            .min(64)
    })
}

type Job = Box<dyn FnOnce() + Send>;

/// The jobs not yet started, shared by the workers and the thread that submitted them.
#[derive(Default)]
struct Jobs {
    queue: Mutex<(VecDeque<Job>, bool)>,
    ready: Condvar,
}

impl Jobs {
    fn lock(&self) -> std::sync::MutexGuard<'_, (VecDeque<Job>, bool)> {
        // A job that panicked is caught inside it, so the lock is never poisoned by one;
        // take the data anyway rather than fail.
        self.queue.lock().unwrap_or_else(|p| p.into_inner())
    }
}

/// A few persistent threads running submitted jobs in submission order (a thread spawn
/// costs 50–100 µs here, more than a small draw's T&L). Each job's result comes back
/// through its own `Pending`; `help` lets the submitting thread run queued jobs itself
/// while it waits, so no core idles at the end of a frame.
pub struct Workers {
    jobs: Arc<Jobs>,
    handles: Vec<JoinHandle<()>>,
}

/// The result of a submitted job, once it has run.
pub struct Pending<R>(Receiver<std::thread::Result<R>>);

impl Workers {
    pub fn new(threads: usize) -> Workers {
        let jobs = Arc::new(Jobs::default());
        let handles = (0..threads)
            .filter_map(|i| {
                let jobs = Arc::clone(&jobs);
                std::thread::Builder::new()
                    .name(format!("softgl-tl-{i}"))
                    .spawn(move || work(&jobs))
                    .ok()
            })
            .collect();
        Workers { jobs, handles }
    }

    /// Whether any worker thread could be started.
    pub fn is_running(&self) -> bool {
        !self.handles.is_empty()
    }

    pub fn submit<R: Send + 'static>(&self, f: impl FnOnce() -> R + Send + 'static) -> Pending<R> {
        let (tx, rx) = channel();
        let job: Job = Box::new(move || {
            let _ = tx.send(catch_unwind(AssertUnwindSafe(f)));
        });
        self.jobs.lock().0.push_back(job);
        self.jobs.ready.notify_one();
        Pending(rx)
    }

    /// Runs queued jobs on the calling thread until none is left unstarted.
    pub fn help(&self) {
        loop {
            let job = self.jobs.lock().0.pop_front();
            match job {
                Some(job) => job(),
                None => return,
            }
        }
    }
}

impl<R> Pending<R> {
    /// Waits for the result; a panic inside the job resumes here.
    pub fn wait(self) -> R {
        match self.0.recv() {
            Ok(Ok(r)) => r,
            Ok(Err(panic)) => resume_unwind(panic),
            Err(_) => panic!("a T&L worker stopped without an answer"),
        }
    }
}

fn work(jobs: &Jobs) {
    loop {
        let job = {
            let mut q = jobs.lock();
            loop {
                if let Some(job) = q.0.pop_front() {
                    break job;
                }
                if q.1 {
                    return;
                }
                q = jobs.ready.wait(q).unwrap_or_else(|p| p.into_inner());
            }
        };
        job();
    }
}

impl Drop for Workers {
    fn drop(&mut self) {
        self.jobs.lock().1 = true;
        self.jobs.ready.notify_all();
        for h in self.handles.drain(..) {
            let _ = h.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_come_back_per_job_and_panics_resume_at_wait() {
        let w = Workers::new(2);
        let pending: Vec<_> = (0..50u64).map(|i| w.submit(move || i * i)).collect();
        w.help();
        let got: Vec<u64> = pending.into_iter().map(Pending::wait).collect();
        assert_eq!(got, (0..50u64).map(|i| i * i).collect::<Vec<_>>());
        let bad = w.submit(|| -> u32 { panic!("job failed") });
        let caught = catch_unwind(AssertUnwindSafe(|| bad.wait()));
        assert!(caught.is_err());
        // The pool still works after a job panicked.
        assert_eq!(w.submit(|| 7).wait(), 7);
    }
}
