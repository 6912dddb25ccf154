//! Properties of every stiffness law: finite output, elastic part ≥ 0 and monotone in δ at any
//! mesh position; the nonlinear law is continuous and C¹.

use gear_core::{Compression, PairGeometry, StiffnessLaw, WheelParameters, WheelSide};
use gear_elasticity::{DamagedTooth, Linear, MeshCycle, Nonlinear, Table};
use proptest::prelude::*;

fn compression(deformation: f64, rate: f64, angle_a: f64, angle_b: f64) -> Compression {
    let a = WheelParameters::external(20, 2e-3, 0.349, 0.02)
        .build("a")
        .unwrap();
    let b = WheelParameters::external(40, 2e-3, 0.349, 0.02)
        .build("b")
        .unwrap();
    let pair = PairGeometry::new(a, b).unwrap();
    Compression {
        deformation,
        rate,
        angle_a,
        angle_b,
        pair: pair.constants,
        geometry: pair
            .at_centre_distance(pair.nominal_centre_distance)
            .unwrap(),
    }
}

/// Every law with parameters drawn by proptest.
fn laws() -> impl Strategy<Value = Vec<Box<dyn StiffnessLaw>>> {
    (
        (1e8f64..1e11, 0.0f64..1e8, 0.0f64..2e-5, 1.0f64..3.0),
        (0.05f64..1.0, 0.0f64..0.6, -1.0f64..1.0),
        (0u32..60, 0.0f64..=1.0, any::<bool>()),
        proptest::collection::vec((1e-7f64..1e-5, 0.0f64..1e11), 1..6),
    )
        .prop_map(|(nl, mc, dt, table)| {
            let nonlinear = Nonlinear::new(nl.0, nl.1, nl.2, nl.3).unwrap();
            let cycle = MeshCycle::new(nl.0, mc.0, nl.1, mc.1)
                .unwrap()
                .with_phase(mc.2)
                .unwrap();
            let wheel = if dt.2 { WheelSide::B } else { WheelSide::A };
            // Table from positive steps in δ and non-negative segment slopes.
            let mut points = vec![[0.0, 0.0]];
            for (step, slope) in table {
                let [d, w] = points[points.len() - 1];
                points.push([d + step, w + slope * step]);
            }
            vec![
                Box::new(Linear::new(nl.0, nl.1).unwrap()) as Box<dyn StiffnessLaw>,
                Box::new(nonlinear),
                Box::new(cycle),
                Box::new(DamagedTooth::new(Box::new(cycle), wheel, dt.0, dt.1).unwrap()),
                Box::new(DamagedTooth::new(Box::new(nonlinear), wheel, dt.0, dt.1).unwrap()),
                Box::new(Table::new(points, nl.1).unwrap()),
            ]
        })
}

proptest! {
    #[test]
    fn every_law_is_finite_non_negative_and_monotone(
        laws in laws(),
        d in 0.0f64..1e-4,
        dd in 0.0f64..1e-5,
        rate in -10.0f64..10.0,
        angle_a in -20.0f64..20.0,
        angle_b in -20.0f64..20.0,
    ) {
        for law in &laws {
            let f0 = law.force(&compression(d, rate, angle_a, angle_b));
            let f1 = law.force(&compression(d + dd, rate, angle_a, angle_b));
            prop_assert!(f0.elastic.is_finite() && f0.damping.is_finite(), "{law:?}: {f0:?}");
            prop_assert!(f0.elastic >= 0.0, "{law:?}: {f0:?}");
            prop_assert!(f1.elastic >= f0.elastic, "{law:?}: {f0:?} then {f1:?}");
            prop_assert!(law.force(&compression(0.0, 0.0, angle_a, angle_b)).elastic == 0.0);
            prop_assert!(law.validate().is_ok());
        }
    }

    #[test]
    fn nonlinear_is_continuous_and_c1(
        k in 1e8f64..1e11,
        knee in 1e-7f64..2e-5,
        p in 1.0f64..4.0,
        at in 0.0f64..1e-4,
    ) {
        let law = Nonlinear::new(k, 0.0, knee, p).unwrap();
        // At the knee: no jump in the force or the slope.
        let h = 1e-6 * knee;
        let step = law.force_per_width(knee + h) - law.force_per_width(knee - h);
        prop_assert!((step - 2.0 * k * h).abs() <= 1e-3 * k * h, "step {step}");
        let left = law.tangent_stiffness_per_width(knee * (1.0 - 1e-12));
        prop_assert!((left / k - 1.0).abs() < 1e-9, "left slope {left}");
        prop_assert_eq!(law.tangent_stiffness_per_width(knee), k);
        // Away from δ = 0 (where the curvature of δ^p, 1 < p < 2, is unbounded) the tangent
        // stiffness is the derivative of the force.
        let at = at + 0.01 * knee;
        let h = 1e-6 * at;
        let fd = (law.force_per_width(at + h) - law.force_per_width(at - h)) / (2.0 * h);
        let tangent = law.tangent_stiffness_per_width(at);
        prop_assert!((fd - tangent).abs() <= 1e-4 * k, "at {at}: {fd} vs {tangent}");
    }
}
