//! The meshes of one epicyclic set with one shared stick-slip machine.

use std::collections::HashMap;

use gear_core::{require_positive, Dotted};

use super::gear_mesh::Delegated;
use super::stick_slip::{SlipState, StickSlip};
use super::{ChannelSpec, ElementContext, ForceElement, Loads};
use crate::error::{ElementError, ModelError};
use crate::tree::{Anchor, BodyTable};
use crate::GearMesh;

/// The meshes of one epicyclic set (planets on one carrier) as one force element whose tooth
/// friction sticks and slips *together*.
///
/// With rigid teeth an epicyclic set has one internal motion, the planets' spin relative to
/// the carrier: every mesh's relative rotation ω_A − ω_B is a fixed multiple r_i of the first
/// mesh's, r_i = c_i / c_0 with c_i = ω'_A − ω'_B from the rolling condition
/// r_bA ω'_A ± r_bB ω'_B = 0 in the carrier frame (ω' = ω − ω_carrier). One stuck mesh
/// already locks the set, so the set has one Forward / Stuck / Backward machine, on the first
/// mesh's ω_A − ω_B, instead of one per mesh (why: docs/decisions.md §16):
/// - stuck, the first mesh's wheels are locked (the lock moment M is solved with the
///   accelerations; the stiff teeth hold the rest of the set) and the set holds while
///   −L_b ≤ M ≤ L_f, the limits of all meshes referred to the first by virtual work:
///   L_f = Σ_i |r_i| L_i(sign(r_i)), L_b likewise;
/// - sliding, each mesh applies its law's sliding friction in its direction sign(r_i)·d.
///
/// The meshes the lock does not hold move by their elastic deflection while the set is stuck
/// (≈ 1e-5 rad/s under a load ramp); a set of several meshes therefore keeps the hysteresis
/// w_small on sliding (it ends past ∓w_small, not at the zero crossing as a single mesh's does:
/// the first mesh's w carries that creep and vibration and would cross zero at once after a
/// break-away, docs/decisions.md §26). w_small should exceed the creep, or a mesh may slide
/// against the set's direction right after a break-away (its friction then briefly feeds
/// power in).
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
        }
    }

    /// Sets the hysteresis w_small (rad/s) of the set's stick-slip guards (default 1e-6 rad/s):
    /// the set starts stuck within ±w_small and, with several meshes, stops sliding past
    /// ∓w_small (a one-mesh set is its mesh: sliding ends at the zero crossing).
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

    /// Relative-rotation ratios r_i = (ω_A − ω_B)_i / (ω_A − ω_B)_0 of rigid rolling.
    fn rolling_ratios(&self) -> Result<Vec<f64>, ModelError> {
        let invalid = |reason: String| ModelError::InvalidElement {
            element: self.name.clone(),
            reason,
        };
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
                return Err(invalid(format!(
                    "mesh `{}` shares no wheel with the rest of the set",
                    self.meshes[open[0]].name()
                )));
            }
        }
        let relative = |m: &GearMesh| {
            let [a, b] = m.anchors();
            rate[&a] - rate[&b]
        };
        let first = relative(&self.meshes[0]);
        Ok(self.meshes.iter().map(|m| relative(m) / first).collect())
    }

    /// Hands each mesh its friction state from the set's.
    fn delegate(&mut self) {
        let Some(f) = self.friction else { return };
        for (i, (m, r)) in self.meshes.iter_mut().zip(&self.ratios).enumerate() {
            m.delegate(match f.state {
                SlipState::Stuck if i == 0 => Delegated::Locked,
                SlipState::Stuck => Delegated::Held,
                SlipState::Forward if *r > 0.0 => Delegated::Forward,
                SlipState::Backward if *r < 0.0 => Delegated::Forward,
                _ => Delegated::Backward,
            });
        }
    }

    /// The first mesh's ω_A − ω_B (rad/s), the set's lock moment and its static limits (N·m)
    /// forward and backward, all in that coordinate.
    fn friction_terms(&self, ctx: &ElementContext) -> Result<(f64, f64, f64, f64), ElementError> {
        let moment = ctx.lock_moment;
        let (mut w, mut forward, mut backward) = (0.0, 0.0, 0.0);
        for (i, (m, r)) in self.meshes.iter().zip(&self.ratios).enumerate() {
            let (w_i, f_i, b_i) = m.friction_terms(&m.evaluate(ctx)?, ctx);
            if i == 0 {
                w = w_i;
            }
            let (ahead, behind) = if *r >= 0.0 { (f_i, b_i) } else { (b_i, f_i) };
            forward += r.abs() * ahead;
            backward += r.abs() * behind;
        }
        Ok((w, moment, forward, backward))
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
        self.ratios = self.rolling_ratios()?;
        Ok(())
    }

    fn prepare(
        &mut self,
        reference: &ElementContext,
        initial: &ElementContext,
    ) -> Result<(), ModelError> {
        for m in &mut self.meshes {
            // A placeholder until the set's state is known: keeps the mesh off its own machine.
            m.delegate(Delegated::Held);
            m.prepare(reference, initial)?;
        }
        self.friction = self.meshes.iter().any(GearMesh::has_stiction).then(|| {
            let [a, b] = self.meshes[0].anchors();
            let w = initial.relative_rotation(a, b).1;
            // Members beside the locked mesh creep and vibrate: sliding ends past ∓w_small.
            if self.meshes.len() > 1 {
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
        self.delegate();
        Ok(())
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        self.meshes.iter().try_for_each(|m| m.apply(ctx, loads))
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        let mut c: Vec<ChannelSpec> = self.meshes.iter().flat_map(|m| m.channels()).collect();
        c.push(ChannelSpec::new(format!("{}.mode", self.name), "1"));
        c
    }

    fn excitations(&self, ctx: &ElementContext, out: &mut Vec<(String, f64)>) {
        for mesh in &self.meshes {
            mesh.excitations(ctx, out);
        }
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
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
        let mut i = 0;
        for m in &self.meshes {
            let n = m.guard_count();
            m.guards(ctx, &mut out[i..i + n]);
            i += n;
        }
        if let (Some(f), Ok((w, moment, forward, backward))) =
            (self.friction, self.friction_terms(ctx))
        {
            out[i..i + 2].copy_from_slice(&f.guards(w, moment, forward, backward));
        }
    }

    fn update_mode(&mut self, ctx: &ElementContext) -> Option<&'static str> {
        let mut changed = None;
        for m in &mut self.meshes {
            if let Some(name) = m.update_mode(ctx) {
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
                self.delegate();
            }
        }
        changed
    }

    fn settle_mode(&mut self, ctx: &ElementContext) -> bool {
        let mut open = false;
        for m in &mut self.meshes {
            open |= m.settle_mode(ctx); // every mesh, not only up to the first open one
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
        self.friction.filter(StickSlip::is_stuck).map(|_| {
            let [a, b] = self.meshes[0].anchors();
            (a, b)
        })
    }
}
