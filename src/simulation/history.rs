//! The alignment history: the lateral track alignment `track.y0` is an input
//! read under the leading wheelset, and each trailing wheelset sees it again
//! when it reaches the same distance. The simulation remembers the input as
//! samples (distance travelled by the leader, y0) in [`SimState::history`]
//! (part of the FMU state), adds one per communication step, forgets those
//! no wheelset can reach again, and interpolates linearly between them.
//!
//! Look-ups keep a cursor per wheelset: successive look-ups of one wheelset
//! move by a sample or less, so a look-up costs O(1) instead of a search.
//!
//! [`SimState::history`]: super::SimState::history

/// Records the input `y0` at the leader's distance `s`: a new sample, or a
/// new value for the last one if it is not behind `s` (a step repeated
/// from the same distance, or a vehicle at rest).
pub(super) fn record(history: &mut Vec<(f64, f64)>, s: f64, y0: f64) {
    match history.last_mut() {
        Some(last) if last.0 >= s => last.1 = y0,
        _ => history.push((s, y0)),
    }
}

/// Forgets the samples before `keep_from` (the distance of the last
/// wheelset less a margin), keeping the one just before it for the
/// interpolation, and moves the `cursors` with them. The front is cut only
/// when it is at least half of the history, so that a step costs O(1)
/// amortised instead of shifting the whole history every time.
pub(super) fn prune(history: &mut Vec<(f64, f64)>, keep_from: f64, cursors: &mut [usize]) {
    let first_needed = history.partition_point(|p| p.0 < keep_from).saturating_sub(1);
    if first_needed > 0 && 2 * first_needed >= history.len() {
        history.drain(..first_needed);
        for c in cursors {
            *c = c.saturating_sub(first_needed);
        }
    }
}

/// Linear interpolation between two samples (distance, value) at `s`.
fn lerp(a: (f64, f64), b: (f64, f64), s: f64) -> f64 {
    a.1 + (b.1 - a.1) * (s - a.0) / (b.0 - a.0)
}

/// y0 at distance `s` from the remembered samples (linear between them,
/// held constant beyond both ends). The search starts at `cursor`, where the
/// previous look-up of the same wheelset ended, and leaves it where this one
/// ended.
pub(super) fn alignment_near(history: &[(f64, f64)], s: f64, cursor: &mut usize) -> f64 {
    let len = history.len();
    match history {
        [] => 0.0,
        [only] => only.1,
        _ => {
            let last = history[len - 1];
            if s >= last.0 {
                return last.1;
            }
            if s <= history[0].0 {
                return history[0].1;
            }
            // The segment j − 1 .. j with history[j − 1].0 <= s < history[j].0.
            let mut j = (*cursor).clamp(1, len - 1);
            while history[j].0 <= s {
                j += 1;
            }
            while history[j - 1].0 > s {
                j -= 1;
            }
            *cursor = j;
            lerp(history[j - 1], history[j], s)
        }
    }
}

/// [`alignment_near`] on the history with the sample `now` (the leader's
/// current position and input) recorded as [`record`] would, without
/// building that history.
pub(super) fn alignment_with_now(history: &[(f64, f64)], now: (f64, f64), s: f64, cursor: &mut usize) -> f64 {
    let len = history.len();
    match history.last() {
        None => now.1,
        Some(&last) if last.0 >= now.0 => {
            let tip = (last.0, now.1);
            if s >= tip.0 || len == 1 {
                return now.1;
            }
            let prev = history[len - 2];
            if s >= prev.0 { lerp(prev, tip, s) } else { alignment_near(&history[..len - 1], s, cursor) }
        }
        Some(&last) => {
            if s >= now.0 {
                now.1
            } else if s > last.0 {
                lerp(last, now, s)
            } else {
                alignment_near(history, s, cursor)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The interpolation of the two samples around `s` by a binary search of
    /// the whole history (the independent reference of the look-ups).
    fn search(h: &[(f64, f64)], s: f64) -> f64 {
        if s >= h[h.len() - 1].0 {
            return h[h.len() - 1].1;
        }
        if s <= h[0].0 {
            return h[0].1;
        }
        let j = h.partition_point(|p| p.0 <= s);
        lerp(h[j - 1], h[j], s)
    }

    /// The incremental look-up gives what a fresh search gives, whatever the
    /// cursor.
    #[test]
    fn incremental_alignment_matches_a_search() {
        let h: Vec<(f64, f64)> = (0..50).map(|i| (0.7 * i as f64, (0.3 * i as f64).sin() * 1e-3)).collect();
        for start in [0usize, 3, 25, 49, 1000] {
            let mut c = start;
            for k in -20..400 {
                let s = 0.091 * k as f64 * if k % 7 == 0 { 0.5 } else { 1.0 };
                assert_eq!(alignment_near(&h, s, &mut c), search(&h, s), "s = {s}, start {start}");
            }
        }
        // With the current sample appended or replacing the last one.
        for now in [(34.3, 2e-3), (40.0, -1e-3)] {
            let mut ext = h.clone();
            record(&mut ext, now.0, now.1);
            assert_eq!(ext.len(), if now.0 > h[h.len() - 1].0 { h.len() + 1 } else { h.len() });
            let mut c = 0;
            for k in 0..450 {
                let s = 0.1 * k as f64;
                assert_eq!(alignment_with_now(&h, now, s, &mut c), search(&ext, s), "s = {s}, now {now:?}");
            }
        }
    }

    /// Pruning keeps every sample a look-up at or beyond `keep_from` needs
    /// (the answers do not change) and moves the cursors with the samples.
    #[test]
    fn pruning_keeps_what_is_still_reachable() {
        let full: Vec<(f64, f64)> = (0..40).map(|i| (i as f64, (0.4 * i as f64).cos())).collect();
        let mut h = full.clone();
        let mut cursors = [30usize, 2];
        prune(&mut h, 25.5, &mut cursors);
        // Samples 0..24 go (25 is the one just before 25.5).
        assert_eq!(h.len(), 15);
        assert_eq!(h[0], full[25]);
        assert_eq!(cursors, [5, 0]);
        let mut c = cursors[0];
        for k in 0..200 {
            let s = 25.5 + 0.07 * k as f64;
            assert_eq!(alignment_near(&h, s, &mut c), search(&full, s), "s = {s}");
        }
        // Less than half of it would go: nothing is cut.
        let mut h = full.clone();
        prune(&mut h, 10.5, &mut cursors);
        assert_eq!(h, full);
    }
}
