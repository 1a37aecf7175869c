//! Steps 1–2 of the search: every start followed down the speed grid, the
//! runs of consecutive speeds overlapping.
//!
//! A branch's run at a speed starts from the handoff ([`Cycle::handoff`]) of
//! its run at the speed above: the state at the first instant that run's
//! periods repeated, not its end. The run above then goes on only to confirm
//! that its envelope does not creep (four seconds more), while the next
//! speed's run is already under way, so a continuation keeps every core busy
//! even when a single branch is left.
//!
//! Merging is judged on the same records: a branch whose run at a speed
//! repeats the cycle of a branch of lower index at that speed (frequency
//! within 1 %, every watched amplitude within 2 %) joins it there, and its
//! run is stopped at its handoff instead of confirming a cycle the other
//! branch confirms. A branch's record for merging is its handoff, or its
//! final run if its periods never repeated; branches are judged in index
//! order, each once every branch below it has its record.
//!
//! A run started from a handoff is tentative until the run above ends: if
//! that one decays, derails or fails after handing off, or its branch
//! merges, the runs below it are cancelled (after a derailment the next
//! speed starts afresh from the pattern). Levels are decided in grid order.
//! What each run starts from, and every decision, is fixed by the runs'
//! results, never by how the work was scheduled, so the diagram does not
//! depend on the number of threads.

use super::run::{Cycle, Outcome, run_watched};
use super::{Pattern, Progress, Search, largest, same_cycle};
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex};

/// What the continuation found for one start.
#[derive(Debug, Clone, Default)]
pub(super) struct Followed {
    /// Its runs down the grid, highest speed first.
    pub runs: Vec<Cycle>,
    /// The branch (an index) it merged into, and the speed at which.
    pub duplicate_of: Option<usize>,
    pub merged_at: Option<f64>,
    /// Still alive at the lowest speed.
    pub alive_at_low: bool,
}

/// A branch's decayed end for the bisection: (branch, its last living run,
/// the speed at which it decayed).
pub(super) type Ended = (usize, Cycle, f64);

/// Where a run starts: its pattern, or a run's handoff at the speed above.
enum Start {
    Pattern,
    From(Cycle),
}

struct Task {
    branch: usize,
    level: usize,
    start: Start,
    cancel: Arc<AtomicBool>,
}

/// The shared state of the workers.
struct Board {
    /// Runs waiting for a thread; the lowest level (then branch) goes first.
    queue: Vec<Task>,
    running: usize,
    /// Each branch's finished runs and handoffs by level, until their level
    /// is decided.
    results: Vec<BTreeMap<usize, Cycle>>,
    handoffs: Vec<BTreeMap<usize, Cycle>>,
    /// Each branch's queued or running runs' cancel flags, by level.
    flags: Vec<BTreeMap<usize, Arc<AtomicBool>>>,
    /// Levels decided so far, and the branches followed at the next one.
    decided: usize,
    active: Vec<usize>,
    /// Merges found at the level being decided: branch → the branch it joins.
    joins: BTreeMap<usize, usize>,
    /// Each branch's last living run (None after a derailment: it restarts).
    living: Vec<Option<Cycle>>,
    out: Vec<Followed>,
    ended: Vec<Ended>,
    /// A worker's panic (a model or progress callback that panicked): the
    /// others stop, and the search re-raises it instead of waiting forever
    /// for the run that died.
    panic: Option<Box<dyn std::any::Any + Send>>,
}

impl Board {
    fn push(&mut self, branch: usize, level: usize, start: Start) {
        let cancel = Arc::new(AtomicBool::new(false));
        self.flags[branch].insert(level, cancel.clone());
        self.queue.push(Task { branch, level, start, cancel });
    }

    fn pop(&mut self) -> Option<Task> {
        let k = (0..self.queue.len()).min_by_key(|&k| (self.queue[k].level, self.queue[k].branch))?;
        Some(self.queue.swap_remove(k))
    }

    /// Cancels every run of `branch` at level `level` and below it (queued
    /// or running).
    fn cancel_from(&mut self, branch: usize, level: usize) {
        for (_, f) in self.flags[branch].split_off(&level) {
            f.store(true, Ordering::Relaxed);
        }
        self.queue.retain(|t| !(t.branch == branch && t.level >= level));
    }

    /// Takes the handoff of a running (not cancelled) task and queues the
    /// next speed from it.
    fn handed_off(&mut self, task: &Task, c: &Cycle, levels: usize) {
        self.handoffs[task.branch].insert(task.level, c.clone());
        if task.level + 1 < levels {
            self.push(task.branch, task.level + 1, Start::From(c.clone()));
        }
    }

    /// Takes the finished run of `task` (not cancelled) and starts what
    /// follows from its end.
    fn finish(&mut self, task: &Task, c: Cycle, levels: usize) {
        let (i, k) = (task.branch, task.level);
        let next = k + 1 < levels;
        match c.outcome {
            // A run that handed off has its successor queued already.
            Outcome::Settled | Outcome::Undecided => {
                if c.handoff.is_none() && next {
                    self.push(i, k + 1, Start::From(c.clone()));
                }
            }
            Outcome::Decayed => self.cancel_from(i, k + 1),
            Outcome::Derailed | Outcome::Failed => {
                self.cancel_from(i, k + 1);
                if next {
                    self.push(i, k + 1, Start::Pattern);
                }
            }
        }
        self.results[i].insert(k, c);
    }

    /// Branch i's record for merging at level d: its handoff, or its final
    /// run if that came without one; None while neither is known.
    fn record(&self, i: usize, d: usize) -> Option<&Cycle> {
        self.handoffs[i].get(&d).or_else(|| self.results[i].get(&d).filter(|c| c.handoff.is_none()))
    }

    /// Decides what can be decided: at the lowest undecided level, the
    /// merges of branches whose records (and those of every branch below
    /// them) are known — a branch that joins another is stopped at once —
    /// and, once every branch that goes on has its final run, the level
    /// itself (the rule of the module docs of [`super`]).
    fn decide(&mut self, speeds: &[f64], starts: &[Pattern], progress: &(dyn Fn(Progress) + Sync)) {
        while self.decided < speeds.len() && !self.active.is_empty() {
            let d = self.decided;
            // Merges, in index order, as far as the records are known.
            let mut kept: Vec<usize> = Vec::new();
            let mut known = true;
            let mut found = Vec::new();
            for &i in &self.active {
                let Some(ci) = self.record(i, d) else {
                    known = false;
                    break;
                };
                if !ci.outcome.alive() {
                    continue;
                }
                match self
                    .joins
                    .get(&i)
                    .copied()
                    .or_else(|| kept.iter().copied().find(|&j| self.record(j, d).is_some_and(|cj| same_cycle(ci, cj))))
                {
                    Some(j) => found.push((i, j)),
                    None => kept.push(i),
                }
            }
            for (i, j) in found {
                if self.joins.insert(i, j).is_none() {
                    // Its run here stops at the record it joined with.
                    let from = if self.handoffs[i].contains_key(&d) { d } else { d + 1 };
                    self.cancel_from(i, from);
                }
            }
            if !known || self.active.iter().any(|&i| !self.joins.contains_key(&i) && !self.results[i].contains_key(&d)) {
                return;
            }
            // The level: every branch's run, in index order.
            let v = speeds[d];
            let mut next = Vec::new();
            for &i in &self.active.clone() {
                let c = match self.joins.get(&i) {
                    Some(&j) => {
                        self.out[i].duplicate_of = Some(j);
                        self.out[i].merged_at = Some(v);
                        let mut c = self.handoffs[i].remove(&d).or_else(|| self.results[i].remove(&d)).expect("a joining record");
                        c.handoff = None;
                        c
                    }
                    None => {
                        let c = self.results[i].remove(&d).expect("checked above");
                        match c.outcome {
                            Outcome::Settled | Outcome::Undecided => {
                                self.living[i] = Some(c.clone());
                                next.push(i);
                            }
                            // A branch ends here (a fresh start that decays ends its pattern).
                            Outcome::Decayed => {
                                if let Some(f) = self.living[i].take() {
                                    self.ended.push((i, f, v));
                                }
                            }
                            // A result: the next speed starts afresh from the pattern.
                            Outcome::Derailed | Outcome::Failed => {
                                self.living[i] = None;
                                next.push(i);
                            }
                        }
                        c
                    }
                };
                let joins = self.joins.get(&i).copied();
                progress(Progress::Run { branch: i, start: starts[i].kind, cycle: &c, refine: false, joins });
                self.out[i].runs.push(c);
                self.handoffs[i].remove(&d);
                self.results[i].remove(&d);
            }
            self.joins.clear();
            self.active = next;
            self.decided += 1;
        }
        if self.decided == speeds.len() {
            for &i in &self.active {
                self.out[i].alive_at_low = self.living[i].is_some();
            }
            self.active.clear();
        }
    }
}

impl Search<'_> {
    /// Follows every start down `speeds` as the module docs say, on as many
    /// threads as rayon's pool has. Returns each start's runs and the
    /// decayed ends for the bisection.
    pub(super) fn continue_down(&self, starts: &[Pattern], speeds: &[f64]) -> (Vec<Followed>, Vec<Ended>) {
        let n = starts.len();
        let mut board = Board {
            queue: Vec::new(),
            running: 0,
            results: vec![BTreeMap::new(); n],
            handoffs: vec![BTreeMap::new(); n],
            flags: vec![BTreeMap::new(); n],
            decided: 0,
            active: (0..n).collect(),
            joins: BTreeMap::new(),
            living: vec![None; n],
            out: vec![Followed::default(); n],
            ended: Vec::new(),
            panic: None,
        };
        for i in 0..n {
            board.push(i, 0, Start::Pattern);
        }
        let shared = (Mutex::new(board), Condvar::new());
        let threads = rayon::current_num_threads().max(1);
        std::thread::scope(|scope| {
            for _ in 0..threads {
                scope.spawn(|| self.work(&shared, starts, speeds));
            }
        });
        let board = shared.0.into_inner().unwrap_or_else(|e| e.into_inner());
        if let Some(payload) = board.panic {
            std::panic::resume_unwind(payload);
        }
        (board.out, board.ended)
    }

    /// One worker: takes the lowest waiting run until none is waiting or
    /// running.
    fn work(&self, shared: &(Mutex<Board>, Condvar), starts: &[Pattern], speeds: &[f64]) {
        let (lock, wake) = shared;
        loop {
            let task = {
                let mut b = lock_board(lock);
                loop {
                    if b.panic.is_some() {
                        wake.notify_all();
                        return;
                    }
                    if let Some(t) = b.pop() {
                        b.running += 1;
                        break t;
                    }
                    if b.running == 0 {
                        wake.notify_all();
                        return;
                    }
                    b = wake.wait(b).unwrap_or_else(|e| e.into_inner());
                }
            };
            let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                self.run_task(&task, starts, speeds, &mut |h: &Cycle| {
                    let mut b = lock_board(lock);
                    if !task.cancel.load(Ordering::Relaxed) {
                        b.handed_off(&task, h, speeds.len());
                        b.decide(speeds, starts, self.progress);
                        wake.notify_all();
                    }
                })
            }));
            let mut b = lock_board(lock);
            b.running -= 1;
            let result = match result {
                Ok(r) => r,
                Err(payload) => {
                    b.panic.get_or_insert(payload);
                    wake.notify_all();
                    return;
                }
            };
            if let Some(flag) = b.flags[task.branch].get(&task.level)
                && Arc::ptr_eq(flag, &task.cancel)
            {
                b.flags[task.branch].remove(&task.level);
            }
            if let Some(c) = result
                && !task.cancel.load(Ordering::Relaxed)
            {
                b.finish(&task, c, speeds.len());
                // The progress callback runs in here: a panic in it stops
                // the search the same way.
                if let Err(payload) = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| b.decide(speeds, starts, self.progress))) {
                    b.panic.get_or_insert(payload);
                }
            }
            wake.notify_all();
        }
    }

    /// The run of `task`; None when it was cancelled.
    fn run_task(&self, task: &Task, starts: &[Pattern], speeds: &[f64], on_handoff: &mut dyn FnMut(&Cycle)) -> Option<Cycle> {
        let p = &starts[task.branch];
        let (mut x, observed, reference) = match &task.start {
            Start::Pattern => (p.state.clone(), self.observed_of(&p.state), p.amplitude),
            Start::From(c) => (c.state.clone(), largest(&c.amplitudes), c.amplitude),
        };
        let spec = self.spec(speeds[task.level], observed, reference);
        run_watched(self.model, &spec, &mut x, on_handoff, &|| task.cancel.load(Ordering::Relaxed))
    }
}

/// The board, also after a worker panicked while holding it.
fn lock_board(m: &Mutex<Board>) -> std::sync::MutexGuard<'_, Board> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}
