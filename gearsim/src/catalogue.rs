//! One view of the four link-time law catalogues: friction, stiffness and forcing-error laws
//! (`gear_core::catalogue`) and tyre laws (`vehicle::catalogue`).

use gear_core::catalogue::{
    forcing_errors, friction_laws, stiffness_laws, ForcingErrorEntry, FrictionLawEntry,
    StiffnessLawEntry,
};
use vehicle::{tyre_laws, TyreLawEntry};

/// The kind of a law: which trait it implements and which catalogue lists it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, clap::ValueEnum)]
pub enum LawKind {
    /// Tooth friction (`gear_core::FrictionLaw`).
    Friction,
    /// Mesh stiffness (`gear_core::StiffnessLaw`).
    Stiffness,
    /// Forcing (transmission) error (`gear_core::ForcingError`).
    Forcing,
    /// Tyre force (`vehicle::TyreLaw`).
    Tyre,
}

impl LawKind {
    /// All kinds, in listing order.
    pub const ALL: [LawKind; 4] = [
        LawKind::Friction,
        LawKind::Stiffness,
        LawKind::Forcing,
        LawKind::Tyre,
    ];

    /// The kind's name as `--kind` takes it.
    pub fn name(self) -> &'static str {
        match self {
            LawKind::Friction => "friction",
            LawKind::Stiffness => "stiffness",
            LawKind::Forcing => "forcing",
            LawKind::Tyre => "tyre",
        }
    }

    /// A heading for listings.
    pub fn heading(self) -> &'static str {
        match self {
            LawKind::Friction => "friction laws (gear_core::FrictionLaw)",
            LawKind::Stiffness => "stiffness laws (gear_core::StiffnessLaw)",
            LawKind::Forcing => "forcing errors (gear_core::ForcingError)",
            LawKind::Tyre => "tyre laws (vehicle::TyreLaw)",
        }
    }
}

/// One catalogue entry of any kind.
#[derive(Clone, Copy)]
pub enum Entry {
    /// A friction law.
    Friction(&'static FrictionLawEntry),
    /// A stiffness law.
    Stiffness(&'static StiffnessLawEntry),
    /// A forcing error.
    Forcing(&'static ForcingErrorEntry),
    /// A tyre law.
    Tyre(&'static TyreLawEntry),
}

impl Entry {
    /// The law's kind.
    pub fn kind(&self) -> LawKind {
        match self {
            Entry::Friction(_) => LawKind::Friction,
            Entry::Stiffness(_) => LawKind::Stiffness,
            Entry::Forcing(_) => LawKind::Forcing,
            Entry::Tyre(_) => LawKind::Tyre,
        }
    }

    /// The typetag name used in scenario files.
    pub fn name(&self) -> &'static str {
        match self {
            Entry::Friction(e) => e.name,
            Entry::Stiffness(e) => e.name,
            Entry::Forcing(e) => e.name,
            Entry::Tyre(e) => e.name,
        }
    }

    /// The one-line summary.
    pub fn summary(&self) -> &'static str {
        match self {
            Entry::Friction(e) => e.summary,
            Entry::Stiffness(e) => e.summary,
            Entry::Forcing(e) => e.summary,
            Entry::Tyre(e) => e.summary,
        }
    }

    /// The default instance as pretty JSON, `{"law": NAME, ...}` with `law` first and the
    /// parameters in their declaration order.
    pub fn template(&self) -> Result<String, serde_json::Error> {
        match self {
            Entry::Friction(e) => serde_json::to_string_pretty(&(e.default)()),
            Entry::Stiffness(e) => serde_json::to_string_pretty(&(e.default)()),
            Entry::Forcing(e) => serde_json::to_string_pretty(&(e.default)()),
            Entry::Tyre(e) => serde_json::to_string_pretty(&(e.default)()),
        }
    }
}

impl std::fmt::Debug for Entry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} law `{}`", self.kind().name(), self.name())
    }
}

/// The linked laws of one kind, sorted by name.
pub fn entries_of(kind: LawKind) -> Vec<Entry> {
    match kind {
        LawKind::Friction => friction_laws().into_iter().map(Entry::Friction).collect(),
        LawKind::Stiffness => stiffness_laws().into_iter().map(Entry::Stiffness).collect(),
        LawKind::Forcing => forcing_errors().into_iter().map(Entry::Forcing).collect(),
        LawKind::Tyre => tyre_laws().into_iter().map(Entry::Tyre).collect(),
    }
}

/// Every linked law, grouped by kind (in [`LawKind::ALL`] order) and sorted by name.
pub fn entries() -> Vec<Entry> {
    LawKind::ALL.into_iter().flat_map(entries_of).collect()
}

/// The laws named `name` (of kind `kind`, if given): one per kind that uses the name.
pub fn find(name: &str, kind: Option<LawKind>) -> Vec<Entry> {
    entries()
        .into_iter()
        .filter(|e| e.name() == name && kind.is_none_or(|k| e.kind() == k))
        .collect()
}
