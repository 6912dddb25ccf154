//! Adding bodies, meshes and couplings of the drive to a model.

use gear_core::{ForcingError, GearContact, PairGeometry, Wheel};
use gear_forcing::NoError;
use planar_mech::{BodySpec, GearMesh, GearSet, Joint, ModelBuilder, RotationalSpringDamper};

use super::configuration::{MeshConfiguration, TvdUnit};
use super::error::TvdError;

/// Collects the drive's parts into a model under a name prefix.
pub(crate) struct Assembly<'a> {
    pub builder: &'a mut ModelBuilder,
    pub config: &'a MeshConfiguration,
    pub density: f64,
    pub prefix: &'a str,
    pub meshes: Vec<String>,
    /// The unit whose parts are being added (selects its law overrides).
    pub unit: TvdUnit,
}

impl Assembly<'_> {
    /// The full name `prefix.name`.
    pub fn name(&self, name: &str) -> String {
        format!("{}.{name}", self.prefix)
    }

    /// Mass (kg) and inertia (kg·m²) of a solid disc of a wheel's reference radius and width.
    pub fn disc(&self, wheel: &Wheel, width: f64) -> (f64, f64) {
        let r = wheel.reference_radius;
        let m = self.density * std::f64::consts::PI * r * r * width;
        (m, 0.5 * m * r * r)
    }

    /// Mass and inertia of a ring gear: an annulus from the reference radius to 4 modules more.
    pub fn annulus(&self, wheel: &Wheel, width: f64) -> (f64, f64) {
        let (inner, outer) = (
            wheel.reference_radius,
            wheel.reference_radius + 4.0 * wheel.parameters.module,
        );
        let m = self.density * std::f64::consts::PI * (outer * outer - inner * inner) * width;
        (m, 0.5 * m * (outer * outer + inner * inner))
    }

    /// Adds a body on a bearing at `at` of `parent` (`housing` or a carrier).
    pub fn body(
        &mut self,
        name: &str,
        (mass, inertia): (f64, f64),
        parent: &str,
        at: [f64; 2],
    ) -> String {
        let full = self.name(name);
        self.builder.body(BodySpec::new(
            &full,
            mass,
            inertia,
            parent,
            Joint::revolute(at[0], at[1]),
        ));
        full
    }

    /// Adds a body welded to the housing at `at` (a sun held by the housing).
    pub fn fixed_body(&mut self, name: &str, at: [f64; 2]) -> String {
        let full = self.name(name);
        self.builder.body(BodySpec::new(
            &full,
            1.0,
            1e-3,
            planar_mech::HOUSING,
            Joint::Rigid {
                offset: at,
                angle: 0.0,
            },
        ));
        full
    }

    /// The mesh `name` between bodies `a` and `b` with wheels `wheel_a`, `wheel_b`, built
    /// with the configuration's laws for this mesh of the current unit (not yet added).
    pub fn gear_mesh(
        &mut self,
        name: &str,
        (a, wheel_a): (&str, Wheel),
        (b, wheel_b): (&str, Wheel),
    ) -> Result<GearMesh, TvdError> {
        let full = self.name(name);
        let pair = PairGeometry::new(wheel_a, wheel_b).map_err(TvdError::gear(&full))?;
        let forcing: Box<dyn ForcingError> = self
            .config
            .forcing
            .get(&full)
            .cloned()
            .unwrap_or_else(|| Box::new(NoError));
        let (friction, stiffness, backlash) = self.config.laws_of(self.unit, &full);
        let contact = GearContact::new(
            pair,
            dyn_clone::clone_box(friction),
            dyn_clone::clone_box(stiffness),
            forcing,
        )
        .with_backlash(backlash)
        .map_err(TvdError::gear(&full))?;
        self.meshes.push(full.clone());
        Ok(GearMesh::new(&full, a, b, contact))
    }

    /// Adds the mesh `name` (see [`Assembly::gear_mesh`]).
    pub fn mesh(&mut self, name: &str, a: (&str, Wheel), b: (&str, Wheel)) -> Result<(), TvdError> {
        let mesh = self.gear_mesh(name, a, b)?;
        self.builder.element(mesh);
        Ok(())
    }

    /// Adds the meshes of one epicyclic set as a [`GearSet`] `name`: their friction sticks
    /// and slips together (one lock for the set's internal motion).
    pub fn mesh_set(&mut self, name: &str, meshes: Vec<GearMesh>) {
        let full = self.name(name);
        self.builder.element(GearSet::new(&full, meshes));
    }

    /// Adds a rotational coupling between two bodies.
    pub fn coupling(&mut self, name: &str, a: &str, b: &str, stiffness: f64, damping: f64) {
        let full = self.name(name);
        self.builder
            .element(RotationalSpringDamper::new(&full, a, b, stiffness, damping));
    }
}
