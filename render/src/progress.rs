//! Render progress: a hook the image loop calls each time a unit of work (a row, or a
//! render block with antialiasing) is finished. Calls are serialised and `done` counts
//! up by one from 1 to `total`, whichever worker finished the unit; the image does not
//! depend on the hook.

use std::fmt;
use std::sync::{Arc, Mutex};

/// `Fn(done, total)`, shared by the workers.
#[derive(Clone)]
pub struct ProgressHook(Arc<dyn Fn(u64, u64) + Send + Sync>);

impl ProgressHook {
    pub fn new(f: impl Fn(u64, u64) + Send + Sync + 'static) -> ProgressHook {
        ProgressHook(Arc::new(f))
    }
}

impl fmt::Debug for ProgressHook {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("ProgressHook")
    }
}

/// Two hooks are equal when they are the same closure.
impl PartialEq for ProgressHook {
    fn eq(&self, other: &ProgressHook) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

/// Counts finished units for an optional hook. Work units take milliseconds or more, so
/// one lock per unit costs nothing measurable, and it keeps the calls in order.
pub(crate) struct Counter<'a> {
    hook: Option<&'a ProgressHook>,
    done: Mutex<u64>,
    total: u64,
}

impl<'a> Counter<'a> {
    pub(crate) fn new(hook: Option<&'a ProgressHook>, total: u64) -> Counter<'a> {
        Counter {
            hook,
            done: Mutex::new(0),
            total,
        }
    }

    /// One more unit is finished.
    pub(crate) fn tick(&self) {
        let Some(hook) = self.hook else {
            return;
        };
        // A hook that panicked poisons the lock; the count itself is still sound.
        let mut done = self.done.lock().unwrap_or_else(|e| e.into_inner());
        *done += 1;
        (hook.0)(*done, self.total);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_up_to_the_total_in_order() {
        let seen = Arc::new(Mutex::new(Vec::new()));
        let log = Arc::clone(&seen);
        let hook = ProgressHook::new(move |d, t| log.lock().unwrap().push((d, t)));
        let c = Counter::new(Some(&hook), 3);
        std::thread::scope(|s| {
            for _ in 0..3 {
                s.spawn(|| c.tick());
            }
        });
        assert_eq!(*seen.lock().unwrap(), [(1, 3), (2, 3), (3, 3)]);
        assert_eq!(hook, hook.clone());
        Counter::new(None, 1).tick();
    }
}
