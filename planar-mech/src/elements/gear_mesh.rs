//! The gear contact as a force element between two wheel bodies.

use gear_core::{FlankMode, ForcingError, FrictionLaw, GearContact, MeshEvaluation, StiffnessLaw};

use super::{ChannelSpec, ElementContext, ForceElement, Loads};
use crate::error::{ElementError, ModelError};
use crate::tree::{Anchor, BodyTable};

/// A gear mesh between wheel bodies A and B (wheel centres at the body origins).
///
/// It applies the contact's (F_x, F_y, τ) to both wheels; the bearings carry the reaction, so
/// epicyclic sets are never over-constrained (paper §2.5). With clearance (backlash, or a
/// centre distance opened past the nominal one) the flank mode Separated / Drive / Coast
/// changes at located events (guards ξ ∓ h).
#[derive(Debug, Clone)]
pub struct GearMesh<F = dyn FrictionLaw, S = dyn StiffnessLaw, E = dyn ForcingError>
where
    F: FrictionLaw + ?Sized,
    S: StiffnessLaw + ?Sized,
    E: ForcingError + ?Sized,
{
    name: String,
    wheels: [String; 2],
    contact: GearContact<F, S, E>,
    anchors: [Anchor; 2],
    mode: FlankMode,
    clearance: bool,
}

impl<F, S, E> GearMesh<F, S, E>
where
    F: FrictionLaw + ?Sized,
    S: StiffnessLaw + ?Sized,
    E: ForcingError + ?Sized,
{
    /// Mesh `name` between bodies `wheel_a` and `wheel_b`.
    pub fn new(name: &str, wheel_a: &str, wheel_b: &str, contact: GearContact<F, S, E>) -> Self {
        Self {
            name: name.into(),
            wheels: [wheel_a.into(), wheel_b.into()],
            contact,
            anchors: [Anchor::Housing; 2],
            mode: FlankMode::Separated,
            clearance: false,
        }
    }

    /// The contact model.
    pub fn contact(&self) -> &GearContact<F, S, E> {
        &self.contact
    }

    /// Current flank mode (meaningful with clearance).
    pub fn mode(&self) -> FlankMode {
        self.mode
    }

    /// Evaluates the contact at this instant.
    pub fn evaluate(&self, ctx: &ElementContext) -> Result<MeshEvaluation, ElementError> {
        let (a, b) = (ctx.frame(self.anchors[0]), ctx.frame(self.anchors[1]));
        Ok(self.contact.evaluate(&a, &b, self.mode)?)
    }

    fn gear_error(&self, e: gear_core::GearError) -> ModelError {
        ModelError::Gear {
            element: self.name.clone(),
            source: e,
        }
    }
}

impl<F, S, E> ForceElement for GearMesh<F, S, E>
where
    F: FrictionLaw + ?Sized,
    S: StiffnessLaw + ?Sized,
    E: ForcingError + ?Sized,
{
    fn name(&self) -> &str {
        &self.name
    }

    fn bind(&mut self, bodies: &BodyTable) -> Result<(), ModelError> {
        self.contact.validate().map_err(|e| self.gear_error(e))?;
        self.anchors = [
            bodies.resolve(&self.name, &self.wheels[0])?,
            bodies.resolve(&self.name, &self.wheels[1])?,
        ];
        Ok(())
    }

    fn prepare(
        &mut self,
        reference: &ElementContext,
        initial: &ElementContext,
    ) -> Result<(), ModelError> {
        let (ra, rb) = (
            reference.frame(self.anchors[0]),
            reference.frame(self.anchors[1]),
        );
        self.contact
            .assemble_at(&ra, &rb)
            .map_err(|e| self.gear_error(e))?;
        let (a, b) = (
            initial.frame(self.anchors[0]),
            initial.frame(self.anchors[1]),
        );
        self.clearance = self.contact.has_clearance();
        self.mode = self
            .contact
            .flank_mode(&a, &b)
            .map_err(|e| self.gear_error(e))?;
        Ok(())
    }

    fn apply(&self, ctx: &ElementContext, loads: &mut Loads) -> Result<(), ElementError> {
        let e = self.evaluate(ctx)?;
        loads.add(self.anchors[0], e.wheel_a.force, e.wheel_a.torque);
        loads.add(self.anchors[1], e.wheel_b.force, e.wheel_b.torque);
        Ok(())
    }

    fn channels(&self) -> Vec<ChannelSpec> {
        let n = &self.name;
        let mut c = vec![
            ChannelSpec::new(format!("{n}.force"), "N"),
            ChannelSpec::new(format!("{n}.friction"), "N"),
            ChannelSpec::new(format!("{n}.deformation"), "m"),
            ChannelSpec::new(format!("{n}.tau_a"), "N.m"),
            ChannelSpec::new(format!("{n}.tau_b"), "N.m"),
            ChannelSpec::new(format!("{n}.pressure_angle"), "rad"),
            ChannelSpec::new(format!("{n}.centre_line_angle"), "rad"),
            ChannelSpec::new(format!("{n}.loss_power"), "W"),
        ];
        if self.clearance {
            c.push(ChannelSpec::new(format!("{n}.mode"), "1"));
        }
        c
    }

    fn record(&self, ctx: &ElementContext, out: &mut Vec<f64>) {
        match self.evaluate(ctx) {
            Ok(e) => out.extend([
                e.normal_force,
                e.friction_force,
                e.kinematics.transmission,
                e.wheel_a.torque,
                e.wheel_b.torque,
                e.kinematics.geometry.pressure_angle,
                e.kinematics.centre_line_angle,
                e.loss_power,
            ]),
            Err(_) => out.extend([f64::NAN; 8]),
        }
        if self.clearance {
            out.push(self.mode.as_number());
        }
    }

    fn guard_count(&self) -> usize {
        if self.clearance {
            2
        } else {
            0
        }
    }

    fn guards(&self, ctx: &ElementContext, out: &mut [f64]) {
        if !self.clearance {
            return;
        }
        if let Ok(e) = self.evaluate(ctx) {
            out.copy_from_slice(&self.contact.guards(&e));
        }
    }

    fn update_mode(&mut self, ctx: &ElementContext) -> Option<&'static str> {
        let (a, b) = (ctx.frame(self.anchors[0]), ctx.frame(self.anchors[1]));
        let mode = self.contact.flank_mode(&a, &b).ok()?;
        if mode == self.mode {
            return None;
        }
        self.mode = mode;
        Some(self.mode_name())
    }

    fn mode_name(&self) -> &'static str {
        if !self.clearance {
            return "no clearance";
        }
        match self.mode {
            FlankMode::Separated => "separated",
            FlankMode::Drive => "drive flank",
            FlankMode::Coast => "coast flank",
        }
    }
}
