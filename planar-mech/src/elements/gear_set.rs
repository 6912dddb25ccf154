//! The meshes of one epicyclic set with one shared stick-slip machine.

use std::collections::HashMap;

use gear_core::{require_positive, Dotted};

use super::gear_mesh::{Delegated, GearMesh};
use super::stick_slip::{SlipState, StickSlip};
use super::{ChannelSpec, ElementContext, ForceElement, Loads};
use crate::error::{ElementError, ModelError};
use crate::tree::{Anchor, BodyTable};

/// The meshes of one epicyclic set (planets on one carrier) as one force element whose tooth
/// friction sticks and slips *together*.
///
/// With rigid teeth an epicyclic set has one internal motion, the planets' spin relative to
/// the carrier: every mesh's relative rotation ω_A − ω_B is a fixed multiple r_i of the first
/// mesh's, r_i = c_i / c_0 with c_i = ω'_A − ω'_B from the rolling condition
/// r_bA ω'_A ± r_bB ω'_B = 0 in the carrier frame (ω' = ω − ω_carrier). One stuck mesh
/// already locks the set, so the set has one Forward / Stuck / Backward machine, on the first
/// mesh's ω_A − ω_B, instead of one per mesh (why: docs/decisions.md §16):
/// - the set's speed w is the first mesh's ω_A − ω_B or, with
///   [`GearSet::with_lock_between`], the relative rate of two chosen wheels of the set
///   scaled to it by rigid rolling, w = s (ω_P − ω_Q);
/// - stuck, those two wheels are locked (the lock moment m is solved with the accelerations;
///   the stiff teeth hold the rest of the set; M = m / s in the first mesh's coordinate),
///   every other mesh keeps the friction moment M_i it slid with as the set stuck (zero
///   while its flanks are apart: the stuck set's friction, statically indeterminate among
///   its meshes, stays continuous across the stick, docs/decisions.md §36), and the set
///   holds while −L_b ≤ M + Σ_i r_i M_i ≤ L_f, the limits of all meshes referred to the
///   first by virtual work: L_f = Σ_i |r_i| L_i(sign(r_i)), L_b likewise;
/// - sliding, each mesh applies its law's sliding friction in its direction sign(r_i)·d.
///
/// The wheels the lock does not hold move by their elastic deflection while the set is stuck
/// (≈ 1e-5 rad/s under a load ramp); a set of several meshes held across its first mesh
/// therefore keeps the hysteresis w_small on sliding (it ends past ∓w_small, not at the zero
/// crossing as a single mesh's does: the first mesh's w carries that creep and vibration and
/// would cross zero at once after a break-away, docs/decisions.md §26). w_small should exceed
/// the creep, or a mesh may slide against the set's direction right after a break-away (its
/// friction then briefly feeds power in). Held between two chosen wheels, the set slides
/// until the zero crossing of their w, which carries no creep: the lock holds it at zero.
///
/// Which two wheels hold the set is a modelling choice; it matters where the set's driving
/// moment sits near its limit, since the lock's own moment still steps at a stick (by the
/// inertia of the motion it stops) and the teeth it does not pin carry that step
/// (docs/decisions.md §35).
///
/// Flank (backlash) and load-direction modes stay per mesh. Requires the meshes to form one
/// connected set whose centre lines turn together (one carrier); channels and events are the
/// meshes' plus `<name>.mode` (−1, 0, +1). With event-free friction laws the set is exactly
/// its meshes side by side.
#[derive(Debug, Clone)]
pub struct GearSet {
    name: String,
    meshes: Vec<GearMesh>,
    ratios: Vec<f64>,
    friction: Option<StickSlip>,
    speed_threshold: f64,
    lock_between: Option<[String; 2]>,
    coordinate: LockCoordinate,
}

/// The relative rotation a set's machine slides on and its lock holds: ω_P − ω_Q of two of
/// its wheels, w = scale (ω_P − ω_Q) in the first mesh's ω_A − ω_B.
#[derive(Debug, Clone, Copy)]
struct LockCoordinate {
    wheels: (Anchor, Anchor),
    scale: f64,
}

impl GearSet {
    /// The set `name` of `meshes` (the first one carries the lock).
    pub fn new(name: &str, meshes: Vec<GearMesh>) -> Self {
        Self {
            name: name.into(),
            meshes,
            ratios: vec![],
            friction: None,
            speed_threshold: 1e-6,
            lock_between: None,
            coordinate: LockCoordinate {
                wheels: (Anchor::Housing, Anchor::Housing),
                scale: 1.0,
            },
        }
    }

    /// Measures and holds the set's internal motion between the wheels `p` and `q` of the set
    /// (bodies of its meshes) instead of the first mesh's: the set's speed is their relative
    /// rate scaled by rigid rolling to the first mesh's, stuck, the lock holds them, and
    /// sliding ends at the zero crossing. For heavy members, such as a differential's two
    /// suns, the speed and the lock carry no light planet's tooth vibration. The two must
    /// turn at different rates in rigid rolling.
    pub fn with_lock_between(mut self, p: &str, q: &str) -> Self {
        self.lock_between = Some([p.into(), q.into()]);
        self
    }

    /// Sets the hysteresis w_small (rad/s) of the set's stick-slip guards (default 1e-6 rad/s):
    /// the set starts stuck within ±w_small and, with several meshes held across the first,
    /// stops sliding past ∓w_small (a one-mesh set is its mesh, and a set held between two
    /// chosen wheels stops at the zero crossing).
    pub fn with_speed_threshold(mut self, speed_threshold: f64) -> Self {
        self.speed_threshold = speed_threshold;
        self
    }

    /// The meshes of the set.
    pub fn meshes(&self) -> &[GearMesh] {
        &self.meshes
    }

    /// The set's stick-slip state (`None` with event-free friction laws).
    pub fn slip_state(&self) -> Option<SlipState> {
        self.friction.map(|f| f.state)
    }

    /// The set's build error for `reason`.
    fn invalid(&self, reason: String) -> ModelError {
        ModelError::InvalidElement {
            element: self.name.clone(),
            reason,
        }
    }

    /// Every wheel's rate in the carrier frame in rigid rolling, the first mesh's wheel A
    /// turning at 1.
    fn rolling_rates(&self) -> Result<HashMap<Anchor, f64>, ModelError> {
        let mut rate: HashMap<Anchor, f64> = HashMap::new();
        rate.insert(self.meshes[0].anchors()[0], 1.0);
        let mut open: Vec<usize> = (0..self.meshes.len()).collect();
        while !open.is_empty() {
            let before = open.len();
            open.retain(|&i| {
                let [a, b] = self.meshes[i].anchors();
                let p = self.meshes[i].contact().pair();
                // r_bA ω'_A + k r_bB ω'_B = 0
                let (ra, rb, k) = (p.wheel_a.base_radius, p.wheel_b.base_radius, p.kind.sign());
                match (rate.get(&a).copied(), rate.get(&b).copied()) {
                    (Some(_), Some(_)) => false,
                    (Some(wa), None) => {
                        rate.insert(b, -ra * wa / (k * rb));
                        false
                    }
                    (None, Some(wb)) => {
                        rate.insert(a, -k * rb * wb / ra);
                        false
                    }
                    (None, None) => true,
                }
            });
            if open.len() == before {
                return Err(self.invalid(format!(
                    "mesh `{}` shares no wheel with the rest of the set",
                    self.meshes[open[0]].name()
                )));
            }
        }
        Ok(rate)
    }

    /// The set's lock coordinate from the rigid rolling rates and the first mesh's relative
    /// rate `first` among them: the chosen wheels' (which must be wheels of the set and turn
    /// at different rates) or the first mesh's.
    fn lock_coordinate(
        &self,
        bodies: &BodyTable,
        rate: &HashMap<Anchor, f64>,
        first: f64,
    ) -> Result<LockCoordinate, ModelError> {
        let Some([p, q]) = &self.lock_between else {
            let [a, b] = self.meshes[0].anchors();
            return Ok(LockCoordinate {
                wheels: (a, b),
                scale: 1.0,
            });
        };
        let wheel = |name: &str| {
            let anchor = bodies.resolve(&self.name, name)?;
            rate.get(&anchor).map(|&r| (anchor, r)).ok_or_else(|| {
                self.invalid(format!(
                    "lock_between: `{name}` is not a wheel of the set's meshes"
                ))
            })
        };
        let ((pa, rp), (qa, rq)) = (wheel(p)?, wheel(q)?);
        if (rp - rq).abs() <= 1e-9 * first.abs() {
            return Err(self.invalid(format!(
                "lock_between: `{p}` and `{q}` turn together in rigid rolling (relative rate \
                 {} of the first mesh's)",
                (rp - rq) / first
            )));
        }
        Ok(LockCoordinate {
            wheels: (pa, qa),
            scale: first / (rp - rq),
        })
    }

    /// The context the meshes see: the lock moment in the first mesh's coordinate.
    fn mesh_context<'a>(&self, ctx: &ElementContext<'a>) -> ElementContext<'a> {
        ElementContext {
            lock_moment: ctx.lock_moment / self.coordinate.scale,
            ..*ctx
        }
    }

    /// The set's speed w (rad/s) in the first mesh's coordinate.
    fn speed(&self, ctx: &ElementContext) -> f64 {
        let (p, q) = self.coordinate.wheels;
        self.coordinate.scale * ctx.relative_rotation(p, q).1
    }

    /// Hands each mesh its friction state from the set's; a mesh held while the set is stuck
    /// keeps its entry of `moments` (N·m; zero where `moments` is short).
    fn delegate(&mut self, moments: &[f64]) {
        let Some(f) = self.friction else { return };
        for (i, (m, r)) in self.meshes.iter_mut().zip(&self.ratios).enumerate() {
            m.delegate(match f.state {
                SlipState::Stuck if i == 0 => Delegated::Locked,
                SlipState::Stuck => Delegated::Held(moments.get(i).copied().unwrap_or(0.0)),
                SlipState::Forward if *r > 0.0 => Delegated::Forward,
                SlipState::Backward if *r < 0.0 => Delegated::Forward,
                _ => Delegated::Backward,
            });
        }
    }

    /// The set's speed w (rad/s), its friction moment while stuck (the lock's and the held
    /// meshes', Σ r_i M_i by virtual work) and its static limits (N·m) forward and backward,
    /// all in the first mesh's ω_A − ω_B.
    fn friction_terms(&self, ctx: &ElementContext) -> Result<(f64, f64, f64, f64), ElementError> {
        let ctx = &self.mesh_context(ctx);
        let (mut forward, mut backward, mut held) = (0.0, 0.0, 0.0);
        for (m, r) in self.meshes.iter().zip(&self.ratios) {
            let (_, f_i, b_i) = m.friction_terms(&m.evaluate(ctx)?, ctx);
            let (ahead, behind) = if *r >= 0.0 { (f_i, b_i) } else { (b_i, f_i) };
            forward += r.abs() * ahead;
            backward += r.abs() * behind;
            held += r * m.held_moment();
        }
        Ok((self.speed(ctx), ctx.lock_moment + held, forward, backward))
    }
}

impl ForceElement for GearSet {
    fn name(&self) -> &str {
        &self.name
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        if self.meshes.is_empty() {
            return Err(ModelError::InvalidElement {
                element: self.name.clone(),
                reason: "a gear set needs at least one mesh".into(),
            });
        }
        require_positive(Dotted(&self.name, "speed_threshold"), self.speed_threshold)?;
        self.meshes.iter_mut().try_for_each(|m| m.bind(bodies))?;
        let rate = self.rolling_rates()?;
        let relative = |m: &GearMesh| {
            let [a, b] = m.anchors();
            rate[&a] - rate[&b]
        };
        let first = relative(&self.meshes[0]);
        self.ratios = self.meshes.iter().map(|m| relative(m) / first).collect();
        self.coordinate = self.lock_coordinate(bodies, &rate, first)?;
        Ok(())
    }

    fn prepare(
        &mut self,
        reference: &ElementContext,
        initial: &ElementContext,
    ) -> Result<(), ModelError> {
        for m in &mut self.meshes {
            // A placeholder until the set's state is known: keeps the mesh off its own machine.
            m.delegate(Delegated::Held(0.0));
            m.prepare(reference, initial)?;
        }
        self.friction = self.meshes.iter().any(GearMesh::has_stiction).then(|| {
            let w = self.speed(initial);
            // Members beside the locked mesh creep and vibrate in its w: sliding ends past
            // ∓w_small. A chosen pair's w is held at zero while stuck: the zero crossing.
            if self.meshes.len() > 1 && self.lock_between.is_none() {
                StickSlip::with_hysteresis(w, self.speed_threshold)
            } else {
                StickSlip::new(w, self.speed_threshold)
            }
        });
        if self.friction.is_none() {
            // Event-free laws: the meshes slide on their own.
            for m in &mut self.meshes {
                m.undelegate();
            }
        }
        self.delegate(&[]);
        Ok(())
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        self.meshes.iter().try_for_each(|m| m.apply(ctx, loads))
    }

    /// Records from the meshes' applied evaluations unless the set is stuck (its members'
    /// moments then come from the lock moment, known after the solve). A sliding set's
    /// context is its meshes' (the lock moment is zero), so the values are `record`'s.
    fn apply_and_record(
        &self,
        ctx: &ElementContext,
        loads: &mut Loads,
        out: &mut Vec<f64>,
    ) -> Result<bool, ElementError> {
        if self.lock().is_some() {
            return self.apply(ctx, loads).map(|()| false);
        }
        let mut recorded = true;
        for m in &self.meshes {
            recorded &= m.apply_and_record(ctx, loads, out)?;
        }
        out.push(self.friction.map_or(0.0, |f| f.as_number()));
        Ok(recorded)
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        let mut c: Vec<ChannelSpec> = self.meshes.iter().flat_map(|m| m.channels()).collect();
        c.push(ChannelSpec::new(format!("{}.mode", self.name), "1"));
        c
    }

    fn excitations(&self, ctx: &ElementContext, out: &mut Vec<(String, f64)>) {
        let ctx = &self.mesh_context(ctx);
        for mesh in &self.meshes {
            mesh.excitations(ctx, out);
        }
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        let ctx = &self.mesh_context(ctx);
        for m in &self.meshes {
            m.record(ctx, out);
        }
        out.push(self.friction.map_or(0.0, |f| f.as_number()));
    }

    fn guard_count(&self) -> usize {
        self.meshes.iter().map(|m| m.guard_count()).sum::<usize>()
            + 2 * usize::from(self.friction.is_some())
    }

    fn guards(&self, ctx: &ElementContext, out: &mut [f64]) {
        let mesh_ctx = &self.mesh_context(ctx);
        let mut i = 0;
        for m in &self.meshes {
            let n = m.guard_count();
            m.guards(mesh_ctx, &mut out[i..i + n]);
            i += n;
        }
        // A sliding set's guards read its speed alone: the limits (every mesh evaluated)
        // only where it is stuck.
        let terms = match self.friction {
            Some(f) if f.is_stuck() => self.friction_terms(ctx),
            _ => Ok((self.speed(mesh_ctx), 0.0, 0.0, 0.0)),
        };
        if let (Some(f), Ok((w, moment, forward, backward))) = (self.friction, terms) {
            out[i..i + 2].copy_from_slice(&f.guards(w, moment, forward, backward));
        }
    }

    fn update_mode(&mut self, ctx: &ElementContext) -> Option<&'static str> {
        let mesh_ctx = &self.mesh_context(ctx);
        let mut changed = None;
        for m in &mut self.meshes {
            if let Some(name) = m.update_mode(mesh_ctx) {
                changed = Some(name);
            }
        }
        if self.friction.is_some() {
            let (w, moment, forward, backward) = self.friction_terms(ctx).ok()?;
            if let Some(name) = self
                .friction
                .as_mut()
                .and_then(|f| f.update(w, moment, forward, backward))
            {
                changed = Some(name);
                // The meshes' friction moments in the state left (sliding, as the set sticks):
                // the held ones keep theirs.
                let moments: Vec<f64> = self
                    .meshes
                    .iter()
                    .map(|m| m.evaluate(mesh_ctx).map_or(0.0, |e| e.friction_moment()))
                    .collect();
                self.delegate(&moments);
            }
        }
        changed
    }

    fn settle_mode(&mut self, ctx: &ElementContext) -> bool {
        let mesh_ctx = &self.mesh_context(ctx);
        let mut open = false;
        for m in &mut self.meshes {
            open |= m.settle_mode(mesh_ctx); // every mesh, not only up to the first open one
        }
        open
    }

    fn mode_name(&self) -> &'static str {
        self.friction.map_or("no stiction", |f| f.name())
    }

    fn can_lock(&self) -> bool {
        self.friction.is_some()
    }

    fn lock(&self) -> Option<(Anchor, Anchor)> {
        self.friction
            .filter(StickSlip::is_stuck)
            .map(|_| self.coordinate.wheels)
    }
}
