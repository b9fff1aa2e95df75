//! The closed-form ball-versus-box cast agrees with parry's shape cast.

use proptest::prelude::*;
use seqasub::kernels::{Segment, World, WorldBox};
use seqasub::kernels::{Vector, point};
use seqasub::tree::Guard;

fn world(center: [f64; 3], half: [f64; 3], yaw: f64) -> World {
    World {
        boxes: vec![WorldBox::new(center, half, yaw)],
        floor: None,
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn closed_form_cast_matches_parry(
        cx in -0.5f64..0.5, cy in -0.5f64..0.5, cz in 0.0f64..1.0,
        hx in 0.01f64..0.6, hy in 0.01f64..0.6, hz in 0.01f64..0.3,
        yaw in -3.2f64..3.2,
        sx in -1.5f64..1.5, sy in -1.5f64..1.5, sz in 0.0f64..2.0,
        theta in 0.0f64..std::f64::consts::PI, phi in 0.0f64..std::f64::consts::TAU,
        radius in 0.001f64..0.05, length in 0.1f64..3.0,
    ) {
        let w = world([cx, cy, cz], [hx, hy, hz], yaw);
        let direction = Vector::new(theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos());
        let s = Segment { start: point([sx, sy, sz]), direction, max_length: length, guard: Guard::Contact };
        let fast = w.observe(radius, &s);
        let reference = w.contact_parry(radius, &s);
        match (fast, reference) {
            (Some(a), Some(b)) => prop_assert!((a - b).abs() < 1e-6, "closed form {} vs parry {}", a, b),
            (None, None) => {}
            (a, b) => {
                // Grazing hits at the very end of the segment may differ by tolerance only.
                let t = a.or(b).unwrap_or(0.0);
                prop_assert!((t - length).abs() < 1e-6, "closed form {:?} vs parry {:?}", a, b);
            }
        }
    }

    #[test]
    fn downward_casts_onto_a_yawed_table_match_parry(
        yaw in -3.2f64..3.2, sx in -0.8f64..0.8, sy in -0.8f64..0.8, z in 0.3f64..1.0,
    ) {
        let w = world([0.0, 0.0, z - 0.02], [0.4, 0.6, 0.02], yaw);
        let s = Segment { start: point([sx, sy, 1.2]), direction: -Vector::z(), max_length: 1.2, guard: Guard::Contact };
        let (a, b) = (w.observe(0.01, &s), w.contact_parry(0.01, &s));
        prop_assert_eq!(a.is_some(), b.is_some());
        if let (Some(a), Some(b)) = (a, b) {
            prop_assert!((a - b).abs() < 1e-6);
        }
    }
}
