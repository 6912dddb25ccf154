//! The Forward / Stuck / Backward friction state machine (Otter, Elmqvist & Mattsson 1999, as
//! in MSL `PartialFriction` and `LossyGear`), shared by gear meshes and bearing friction.

/// The friction mode of an element with stiction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SlipState {
    /// Sliding with positive relative speed w > 0.
    Forward,
    /// Relative motion locked: the lock moment is solved with the accelerations.
    Stuck,
    /// Sliding with negative relative speed w < 0.
    Backward,
}

/// Forward / Stuck / Backward with located transitions.
///
/// - Forward ends where w crosses zero, Backward likewise (as MSL's `PartialFriction`: the
///   sliding friction never acts with the relative motion, so it never feeds power in);
///   the guards carry a slack of 1e-6 w_small (1e-12 rad/s by default) so that no guard starts
///   at exactly zero after a break-away from a pinned w = 0, and the switch happens beyond
///   half of it. The element then tries Stuck, and the model re-solves (a reversal goes on to
///   the other sliding mode at the same instant when the lock moment exceeds the limit).
/// - Stuck ends when the lock moment M exceeds the static limit in either direction
///   (StartForward: M > M_max,forward; StartBackward: M < −M_max,backward).
/// - On entering Stuck the relative speed is pinned to exactly zero by the engine.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StickSlip {
    /// Current mode.
    pub state: SlipState,
    /// Speed w_small, rad/s: an element starting within ±w_small is taken as stuck; the
    /// sliding guards' slack is 1e-6 w_small, or w_small itself with `hysteresis`.
    pub speed_threshold: f64,
    /// Sliding ends only once w passes ∓w_small (not at the zero crossing): for a gear set,
    /// whose w (the first mesh's) carries the members' elastic vibration, which would cross
    /// zero right after every break-away and chatter (docs/decisions.md §16, §26).
    pub hysteresis: bool,
}

impl StickSlip {
    /// The mode implied by a relative speed `w` at the start: sliding beyond ±w_small, else
    /// stuck (the model then checks the lock moment against the limits).
    pub fn new(w: f64, speed_threshold: f64) -> Self {
        let state = if w > speed_threshold {
            SlipState::Forward
        } else if w < -speed_threshold {
            SlipState::Backward
        } else {
            SlipState::Stuck
        };
        Self {
            state,
            speed_threshold,
            hysteresis: false,
        }
    }

    /// Like [`StickSlip::new`], sliding ending only past ∓w_small (see `hysteresis`).
    pub fn with_hysteresis(w: f64, speed_threshold: f64) -> Self {
        Self {
            hysteresis: true,
            ..Self::new(w, speed_threshold)
        }
    }

    /// Whether the relative motion is locked.
    pub fn is_stuck(&self) -> bool {
        self.state == SlipState::Stuck
    }

    /// −1 backward, 0 stuck, +1 forward (MSL mode numbers).
    pub fn as_number(&self) -> f64 {
        match self.state {
            SlipState::Forward => 1.0,
            SlipState::Stuck => 0.0,
            SlipState::Backward => -1.0,
        }
    }

    /// The mode in words.
    pub fn name(&self) -> &'static str {
        match self.state {
            SlipState::Forward => "forward",
            SlipState::Stuck => "stuck",
            SlipState::Backward => "backward",
        }
    }

    /// Guard values: sliding `[w ± 1e-6 w_small, 1]`, stuck `[M_max,f − M + ε, M_max,b + M + ε]`
    /// with ε = 1e-12 (1 N·m + M_max,f + M_max,b): no guard starts at exactly zero, not even
    /// for an unloaded stuck element whose limits and moment are all zero.
    pub fn guards(&self, w: f64, moment: f64, limit_forward: f64, limit_backward: f64) -> [f64; 2] {
        let slack = Self::moment_slack(limit_forward, limit_backward);
        match self.state {
            SlipState::Forward => [w + self.speed_slack(), 1.0],
            SlipState::Backward => [w - self.speed_slack(), 1.0],
            SlipState::Stuck => [
                limit_forward - moment + slack,
                limit_backward + moment + slack,
            ],
        }
    }

    /// The slack of the sliding guards, 1e-6 w_small (far above the round-off of a pinned
    /// relative speed, far below any sliding speed a friction law resolves), or w_small with
    /// `hysteresis`.
    fn speed_slack(&self) -> f64 {
        if self.hysteresis {
            self.speed_threshold
        } else {
            1e-6 * self.speed_threshold
        }
    }

    fn moment_slack(limit_forward: f64, limit_backward: f64) -> f64 {
        1e-12 * (1.0 + limit_forward.abs() + limit_backward.abs())
    }

    /// The transition at an event; returns the new mode's name when it changed.
    ///
    /// The stuck guards cross zero at M = M_max + ε; the switch happens beyond M_max + ε/2,
    /// far outside rounding of the located crossing; likewise a sliding element sticks once w
    /// is half the speed slack past zero.
    pub fn update(
        &mut self,
        w: f64,
        moment: f64,
        limit_forward: f64,
        limit_backward: f64,
    ) -> Option<&'static str> {
        let speed = 0.5 * self.speed_slack();
        let slack = Self::moment_slack(limit_forward, limit_backward);
        let next = match self.state {
            SlipState::Forward if w < -speed => SlipState::Stuck,
            SlipState::Backward if w > speed => SlipState::Stuck,
            SlipState::Stuck if moment >= limit_forward + 0.5 * slack => SlipState::Forward,
            SlipState::Stuck if -moment >= limit_backward + 0.5 * slack => SlipState::Backward,
            s => s,
        };
        if next == self.state {
            return None;
        }
        self.state = next;
        Some(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transitions_follow_the_state_machine() {
        let mut s = StickSlip::new(1.0, 1e-6);
        assert_eq!(s.state, SlipState::Forward);
        // Sliding forward ends at the zero crossing of w, not at −w_small.
        assert_eq!(s.update(1e-9, 0.0, 1.0, 1.0), None);
        assert!(s.guards(1e-9, 0.0, 1.0, 1.0)[0] > 0.0);
        assert!(s.guards(-1e-9, 0.0, 1.0, 1.0)[0] < 0.0);
        assert_eq!(s.update(-1e-9, 0.0, 1.0, 1.0), Some("stuck"));
        assert_eq!(s.update(0.0, 0.0, 1.0, 1.0), None);
        assert!(s.guards(0.0, 0.0, 1.0, 1.0).iter().all(|&g| g > 0.0));
        let mut s = StickSlip::new(1.0, 1e-6);
        // A break-away from a pinned w = 0 does not stick again at once.
        assert_eq!(s.update(0.0, 0.0, 1.0, 1.0), None);
        assert!(s.guards(0.0, 0.0, 1.0, 1.0)[0] > 0.0);
        assert_eq!(s.update(-2e-6, 0.0, 1.0, 1.0), Some("stuck"));
        // With hysteresis sliding ends only past −w_small.
        let mut h = StickSlip::with_hysteresis(1.0, 1e-6);
        assert_eq!(h.update(-0.5e-6, 0.0, 1.0, 1.0), None);
        assert_eq!(h.update(-2e-6, 0.0, 1.0, 1.0), Some("stuck"));
        assert_eq!(s.update(0.0, 0.5, 1.0, 1.0), None);
        assert!(s.guards(0.0, 0.5, 1.0, 1.0).iter().all(|&g| g > 0.0));
        assert_eq!(s.update(0.0, -1.5, 1.0, 1.0), Some("backward"));
        assert!(s.guards(0.0, 0.0, 1.0, 1.0)[0] < 0.0);
        assert_eq!(StickSlip::new(0.0, 1e-6).state, SlipState::Stuck);
    }
}
