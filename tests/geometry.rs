//! Contact geometry against parry, which seqasub did not write: the closed-form casts of boxes,
//! cylinders, capsules and spheres in any orientation agree with parry's shape casts; no guarded motion ends
//! inside a solid (by parry's distance query); a slide on a lower solid towards an upper one is
//! blocked where the ball meets it; the simulator and the particles' predictions agree.

use parry3d_f64::math::Isometry;
use parry3d_f64::query;
use parry3d_f64::shape::{Ball, Capsule, ConvexPolyhedron, Cuboid, Cylinder};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use seqasub::kernels::{
    Belief, Frame, Segment, Shift, Solid, TransferPlanner, Vector, World, WorldSet, point, predict, transfer_path,
};
use seqasub::tree::Guard;
use seqasub::{Backend, Motion, Simulator, Trajectory};
use std::sync::Arc;

fn unit(theta: f64, phi: f64) -> Vector {
    Vector::new(theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos())
}

/// The closed form and parry agree on a cast: the same distance, or, at a grazing touch (where
/// parry's distance tolerance moves its answer along the segment), two distances at both of which
/// the ball touches the solid to 1e-6 m by parry's distance query.
fn agree(solid: &Solid, s: &Segment, radius: f64) -> Result<(), TestCaseError> {
    let (fast, reference) = (solid.contact(radius, s), solid.contact_parry(radius, s));
    let touching = |t: f64| {
        let p = [0, 1, 2].map(|k| s.start[k] + s.direction[k] * t);
        (parry_distance(solid, p) - radius).abs() < 1e-6
    };
    // The ball stays out of the solid before `t` (sampled, by parry's distance query).
    let clear_before = |t: f64| {
        (0..64).all(|k| {
            let u = t * k as f64 / 64.0;
            let p = [0, 1, 2].map(|i| s.start[i] + s.direction[i] * u);
            parry_distance(solid, p) >= radius - 1e-6
        })
    };
    match (fast, reference) {
        // The same touch; or two grazing touches; or parry's cast is wrong (its ball is inside
        // the solid there: parry's mesh cast can miss a first touch, seen on the bracket) and the
        // closed form's is a touch with the ball clear of the solid before it.
        (Some(a), Some(b)) => prop_assert!(
            (a - b).abs() < 1e-6 || (touching(a) && touching(b)) || (touching(a) && !touching(b) && clear_before(a)),
            "closed form {} vs parry {}",
            a,
            b
        ),
        (None, None) => {}
        (a, b) => {
            // Grazing hits at the very end of the segment may differ by tolerance only.
            let t = a.or(b).unwrap_or(0.0);
            prop_assert!(
                (t - s.max_length).abs() < 1e-6 || touching(t),
                "closed form {:?} vs parry {:?}",
                a,
                b
            );
        }
    }
    Ok(())
}

/// The solid as parry sees it, from its own description (not seqasub's conversion).
fn parry_distance(solid: &Solid, p: [f64; 3]) -> f64 {
    let ball = Ball::new(1e-12);
    let at = Isometry::translation(p[0], p[1], p[2]);
    let rotation = |frame: &Frame| {
        let r = frame.rotation();
        let m = nalgebra::Matrix3::new(
            r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
        );
        let o = frame.origin();
        Isometry::from_parts(
            nalgebra::Translation3::new(o[0], o[1], o[2]),
            nalgebra::UnitQuaternion::from_matrix(&m),
        )
    };
    let d = match solid {
        Solid::Box { frame, half } => query::distance(
            &at,
            &ball,
            &rotation(frame),
            &Cuboid::new(Vector::new(half[0], half[1], half[2])),
        ),
        Solid::Cylinder {
            frame,
            radius,
            half_height,
        } => {
            let turn = nalgebra::UnitQuaternion::from_axis_angle(&Vector::x_axis(), std::f64::consts::FRAC_PI_2);
            query::distance(
                &at,
                &ball,
                &(rotation(frame) * turn),
                &Cylinder::new(*half_height, *radius),
            )
        }
        Solid::Capsule {
            frame,
            radius,
            half_length,
        } => query::distance(&at, &ball, &rotation(frame), &Capsule::new_z(*half_length, *radius)),
        Solid::Sphere { centre, radius } => query::distance(
            &at,
            &ball,
            &Isometry::translation(centre[0], centre[1], centre[2]),
            &Ball::new(*radius),
        ),
        Solid::Convex { frame, hull, .. } => query::distance(&at, &ball, &rotation(frame), &**hull),
        Solid::Mesh { frame, mesh, scale } => {
            // In the file's units: the point moved into the mesh's frame and unscaled.
            let local = rotation(frame).inverse_transform_point(&point(p));
            let at = Isometry::translation(local.x / scale, local.y / scale, local.z / scale);
            query::distance(&at, &ball, &Isometry::identity(), mesh.trimesh()).map(|d| d * scale)
        }
    };
    d.unwrap_or(f64::NAN)
}

/// The shipped bracket's mesh, read and built once.
fn bracket_mesh() -> Arc<seqasub::kernels::ParryMesh> {
    static MESH: std::sync::OnceLock<Arc<seqasub::kernels::ParryMesh>> = std::sync::OnceLock::new();
    MESH.get_or_init(|| {
        let bytes = std::fs::read("hierarchies/assets/bracket.obj").expect("the shipped bracket");
        let data = seqasub::mesh::parse("bracket.obj", &bytes).expect("the bracket parses");
        seqasub::kernels::ParryMesh::of(&data).expect("parry accepts it")
    })
    .clone()
}

prop_compose! {
    fn any_solid()(
        kind in 0..6usize,
        cx in -0.3f64..0.3, cy in -0.3f64..0.3, cz in 0.1f64..0.8,
        a in 0.02f64..0.4, b in 0.02f64..0.4, c in 0.02f64..0.3,
        roll in -3.2f64..3.2, pitch in -1.5f64..1.5, yaw in -3.2f64..3.2,
    ) -> Solid {
        let frame = Frame::new([cx, cy, cz], [roll, pitch, yaw]);
        match kind {
            0 => Solid::Box { frame, half: [a, b, c] },
            1 => Solid::Cylinder { frame, radius: a, half_height: c },
            2 => Solid::Sphere { centre: [cx, cy, cz], radius: a },
            // The bracket (200 x 100 x 140 mm), scaled from 0.6 to 2.5 times.
            3 => Solid::Mesh { frame, mesh: bracket_mesh(), scale: 0.0005 + 0.005 * a },
            4 => Solid::Capsule { frame, radius: a, half_length: c },
            _ => {
                let corners: Vec<_> = [(-a, -b, 0.0), (a, -b, 0.0), (0.0, b, 0.0), (0.0, 0.0, 2.0 * c)]
                    .iter()
                    .map(|(x, y, z)| point([*x, *y, *z]))
                    .collect();
                let hull = ConvexPolyhedron::from_convex_hull(&corners).expect("a tetrahedron");
                Solid::Convex { frame, hull: Arc::new(hull), bound: (a * a + b * b + 4.0 * c * c).sqrt() }
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, rng_seed: RngSeed::Fixed(1), ..ProptestConfig::default() })]

    #[test]
    fn closed_form_casts_match_parry(
        solid in any_solid(),
        sx in -1.0f64..1.0, sy in -1.0f64..1.0, sz in 0.0f64..1.5,
        theta in 0.0f64..std::f64::consts::PI, phi in 0.0f64..std::f64::consts::TAU,
        radius in 0.001f64..0.05, length in 0.1f64..3.0,
    ) {
        let s = Segment { start: point([sx, sy, sz]), direction: unit(theta, phi), max_length: length, guard: Guard::Contact };
        agree(&solid, &s, radius)?;
    }

    #[test]
    fn casts_aimed_at_a_solid_match_parry(
        solid in any_solid(),
        theta in 0.0f64..std::f64::consts::PI, phi in 0.0f64..std::f64::consts::TAU,
        ox in -0.2f64..0.2, oy in -0.2f64..0.2, oz in -0.2f64..0.2,
        radius in 0.001f64..0.05,
    ) {
        // From 1.5 m away, straight at a point near the solid's centre: most of these hit.
        let (low, high) = solid.aabb();
        let target = [0, 1, 2].map(|k| 0.5 * (low[k] + high[k]));
        let d = unit(theta, phi);
        let start = point([target[0] + ox - 1.5 * d.x, target[1] + oy - 1.5 * d.y, target[2] + oz - 1.5 * d.z]);
        let s = Segment { start, direction: d, max_length: 3.0, guard: Guard::Contact };
        agree(&solid, &s, radius)?;
    }

    #[test]
    fn no_motion_ends_inside_a_solid(
        first in any_solid(), second in any_solid(),
        sx in -0.6f64..0.6, sy in -0.6f64..0.6, sz in 1.2f64..1.6,
        theta in 2.0f64..std::f64::consts::PI, phi in 0.0f64..std::f64::consts::TAU,
        heading in 0.0f64..std::f64::consts::TAU,
    ) {
        let radius = 0.01;
        let world = World { solids: vec![first, second], floor: Some(0.0), shift: Default::default() };
        // From a start clear of every solid (one already touching one touches at once, where it
        // is: found by this test, the case is in the regressions file).
        prop_assume!(world.solids.iter().all(|solid| parry_distance(solid, [sx, sy, sz]) >= radius));
        let touch = Segment { start: point([sx, sy, sz]), direction: unit(theta, phi), max_length: 3.0, guard: Guard::Contact };
        let Some(hit) = world.observe(radius, &touch) else { return Ok(()) };
        let end = [0, 1, 2].map(|k| touch.start[k] + touch.direction[k] * hit.distance);
        for solid in &world.solids {
            prop_assert!(parry_distance(solid, end) >= radius - 1e-6, "a touch ends inside {:?}", solid);
        }
        // A slide from there along the surface it stands on ends outside every solid too.
        let slide = Segment { start: point(end), direction: Vector::new(heading.cos(), heading.sin(), 0.0), max_length: 1.0, guard: Guard::Release };
        if let Some(outcome) = world.observe(radius, &slide) {
            let stop = [0, 1, 2].map(|k| slide.start[k] + slide.direction[k] * outcome.distance);
            for solid in &world.solids {
                let gap = parry_distance(solid, stop);
                prop_assert!(gap >= radius - 2e-3, "a slide ends {} inside {:?} ({:?})", radius - gap, solid, outcome);
            }
        }
    }

    #[test]
    fn a_slide_on_a_lower_box_towards_an_upper_one_is_blocked_where_they_meet(
        lower in 0.2f64..1.0, upper in 0.02f64..0.3, half in 0.05f64..0.2,
        offset in -0.1f64..0.1, yaw in -3.2f64..3.2, start in 0.05f64..0.3, radius in 0.003f64..0.02,
    ) {
        // A 1 m square lower box with an upper box on it, both yawed alike; the ball slides on
        // the lower top along the boxes' own x axis towards the upper box's -x side.
        // The ball starts on the lower top, `start` before the upper box.
        let start = start.min(0.5 + offset - half - radius - 0.01);
        prop_assume!(start > 0.01);
        let frame = Frame::new([0.0, 0.0, 0.0], [0.0, 0.0, yaw]);
        let world = World {
            solids: vec![
                Solid::cuboid([0.0, 0.0, lower / 2.0], [0.5, 0.5, lower / 2.0], [0.0, 0.0, yaw]),
                Solid::cuboid(frame.to_world([offset, 0.0, lower + upper / 2.0]), [half, half, upper / 2.0], [0.0, 0.0, yaw]),
            ],
            floor: Some(0.0),
            shift: Default::default(),
        };
        let from = frame.to_world([offset - half - radius - start, 0.0, lower + radius]);
        let axis = frame.to_world([1.0, 0.0, 0.0]);
        let s = Segment { start: point(from), direction: Vector::new(axis[0], axis[1], 0.0), max_length: 1.0, guard: Guard::Release };
        let outcome = world.observe(radius, &s).expect("the slide stops");
        prop_assert!(outcome.blocked, "{:?}", outcome);
        prop_assert!((outcome.distance - start).abs() < 1e-6, "{:?} vs {}", outcome, start);
    }
}

/// The simulator (the truth's world) and the predictions (every particle's world, built in one
/// allocation with shared hulls) give the same outcome for the same parameters, on a world of
/// every kind of solid.
#[test]
fn the_simulator_and_the_predictions_agree() {
    let source = r#"
        world {
            param x ~ normal(0 m, 2 cm)
            param h ~ normal(0.75 m, 2 cm)
            param a ~ normal(0 deg, 20 deg)
            floor at 0 m
            box table { center [x, 0, h - 2 cm] size [60 cm, 40 cm, 4 cm] yaw a }
            box block { center [x + 10 cm, 0, h + 5 cm] size [10 cm, 10 cm, 10 cm] yaw a roll 5 deg }
            cylinder mug { center [x - 10 cm, 5 cm, h + 5 cm] radius 4 cm height 10 cm }
            sphere globe { center [x - 15 cm, -10 cm, h + 3 cm] radius 3 cm }
            convex wedge { points [[0, 0, 0], [6 cm, 0, 0], [0, 6 cm, 0], [0, 0, 6 cm]] center [x, -12 cm, h] yaw a pitch 10 deg }
        }
        probe { ball 1 cm noise 0.000000001 mm miss 0.01 home [0, 0, 1.3 m] }
        belief { particles 64 seed 3 }
        root task R { children T goal reach [0, 0, 1 m] }
        task T { localizes x until budget 1
            actions 1 { start at [0, 0, 1.2 m] move down until contact within 1 m } }
    "#;
    let tree = seqasub::compile(source).unwrap_or_else(|e| panic!("{}", e.render(false)));
    let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(5);
    let belief = Belief::from_prior(&tree, 64, &mut rng);
    let mut motions = Vec::new();
    for i in 0..40 {
        let u = i as f64 / 40.0;
        let start = [-0.3 + 0.6 * u, 0.15 - 0.3 * ((7.0 * u) % 1.0), 1.2];
        motions.push(Motion {
            start,
            direction: [0.0, 0.0, -1.0],
            max_length: 1.2,
            guard: Guard::Contact,
            speed: 0.05,
            noise: None,
            miss: None,
            on_surface: false,
        });
        let heading = 6.0 * u;
        for z in [0.76, 0.81, 0.86] {
            motions.push(Motion {
                start: [start[0], start[1] * 0.5, z],
                direction: [heading.cos(), heading.sin(), 0.0],
                max_length: 0.4,
                guard: Guard::Release,
                speed: 0.05,
                noise: None,
                miss: None,
                on_surface: false,
            });
        }
    }
    let executed = vec![false; motions.len()];
    let predictions = predict(&tree, &belief, &motions, &executed);
    let (mut events, mut blocked) = (0, 0);
    for i in 0..belief.len() {
        let mut sim = Simulator::new(&tree, belief.particle(i), 1);
        for (m, motion) in motions.iter().enumerate() {
            let observed = sim
                .execute(m, &Trajectory::new(motion.start, motion))
                .expect("the simulator answers");
            let value = observed.value();
            let predicted = predictions[m][i];
            if value.is_finite() || predicted.is_finite() {
                assert!(
                    (value - predicted).abs() < 1e-6,
                    "particle {i}, motion {m}: simulator {value} vs prediction {predicted}"
                );
                events += 1;
                blocked += usize::from(observed.blocked);
            }
        }
    }
    // The test means something: most motions fire, and some slides are blocked.
    assert!(events > belief.len() * motions.len() / 2, "{events}");
    assert!(blocked > 100, "{blocked}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, rng_seed: RngSeed::Fixed(1), ..ProptestConfig::default() })]

    /// A wall that every particle agrees stands between two points (its position and height
    /// uncertain, but always in the way): the planned transfer keeps the probe's clearance (1 cm,
    /// the default) from it in every particle's world, and in the simulator's world of any
    /// particle it is flown without a collision; the straight segment would have collided, and
    /// the simulator reports that collision and goes on.
    #[test]
    fn a_transfer_never_crosses_an_object_every_particle_agrees_on(
        seed in 0u64..1000, fx in -0.6f64..-0.3, tx in 0.3f64..0.6, y in -0.2f64..0.2, z in 0.75f64..0.9,
    ) {
        let source = r#"
            world {
                param wx ~ normal(0 m, 3 cm) in [-10 cm, 10 cm]
                param wh ~ normal(30 cm, 2 cm) in [20 cm, 40 cm]
                floor at 0 m
                box table { center [0, 0, 0.68 m] size [1.6 m, 1 m, 4 cm] }
                box wall { center [wx, 0, 0.7 m + wh / 2] size [4 cm, 1 m, wh] }
            }
            probe { ball 1 cm noise 1 mm home [0, 0, 1.5 m] }
            belief { particles 200 }
            root task R { children T goal reach [0, 0, 1.2 m] }
            task T { localizes wx until budget 1
                actions 1 { start at [0.4 m, 0, 0.8 m] move down until contact within 1 m } }
        "#;
        let tree = seqasub::compile(source).map_err(|e| TestCaseError::fail(e.render(false)))?;
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(seed);
        let belief = Belief::from_prior(&tree, 200, &mut rng);
        let planner = TransferPlanner::new(&tree, &belief.weights, |i| belief.particle(i));
        let (from, to) = ([fx, y, z], [tx, -y, z]);
        let possible = planner.possible(from, &[]);
        prop_assert!(possible.iter().all(|p| *p), "the probe in mid-air contradicts no world");
        let (plan, risk) = planner.plan(from, to, None, false, &possible);
        prop_assert!(plan.lift.is_some(), "{:?}", plan);
        prop_assert_eq!(risk, 0.0);
        let path = transfer_path(from, to, plan);
        let worlds = WorldSet::new(&tree, belief.len(), |i| belief.particle(i));
        let tolerance = 0.003;
        for i in 0..worlds.len() {
            let w = worlds.get(i);
            // A ball of the probe's radius and its clearance, all along the path.
            prop_assert!(w.transfer_collision(0.02 + tolerance, tolerance, &path).is_none(), "particle {} comes within the clearance on {:?}", i, path);
            prop_assert!(w.transfer_collision(0.01, tolerance, &[from, to]).is_some(), "the straight transfer was clear for {}", i);
        }
        let motion = Motion { start: to, direction: [0.0, 0.0, -1.0], max_length: 1.0, guard: Guard::Contact, speed: 0.1, noise: None, miss: None, on_surface: false };
        let mut sim = Simulator::new(&tree, belief.particle(0), 1);
        let flown = sim.execute(1, &Trajectory::planned(from, &motion, plan)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert!(flown.collision.is_none(), "{:?}", flown.collision);
        // The straight transfer through the wall is never silent: the simulator records where it
        // ran into the wall, on which leg, and goes on.
        let straight = sim.execute(2, &Trajectory::new(from, &motion)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let collision = straight.collision.ok_or_else(|| TestCaseError::fail("no collision on the straight transfer"))?;
        prop_assert_eq!(collision.leg.to_string(), "the straight transfer");
        prop_assert!((collision.at[0] - belief.particle(0)[0]).abs() < 0.05, "{:?}", collision.at);
    }
}

/// The shipped bracket, posed: its mesh is what the sweep and parry are compared on.
fn bracket(frame: Frame) -> Solid {
    Solid::Mesh {
        frame,
        mesh: bracket_mesh(),
        scale: 0.001,
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, rng_seed: RngSeed::Fixed(1), ..ProptestConfig::default() })]

    /// The closed-form sweep of a ball against the bracket's 414 triangles agrees with parry's
    /// shape cast against its triangle mesh, in any pose, from any side.
    #[test]
    fn the_mesh_sweep_matches_parry(
        roll in -3.2f64..3.2, pitch in -1.5f64..1.5, yaw in -3.2f64..3.2,
        theta in 0.0f64..std::f64::consts::PI, phi in 0.0f64..std::f64::consts::TAU,
        ox in -0.12f64..0.12, oy in -0.07f64..0.07, oz in -0.05f64..0.15,
        radius in 0.001f64..0.02,
    ) {
        let solid = bracket(Frame::new([0.0, 0.0, 0.7], [roll, pitch, yaw]));
        let d = unit(theta, phi);
        let start = point([ox - 0.5 * d.x, oy - 0.5 * d.y, 0.7 + oz - 0.5 * d.z]);
        let s = Segment { start, direction: d, max_length: 1.0, guard: Guard::Contact };
        agree(&solid, &s, radius)?;
    }

    /// A box written as a mesh of 12 triangles touches where the closed-form box does.
    #[test]
    fn a_box_as_a_mesh_is_the_box(
        roll in -3.2f64..3.2, pitch in -1.5f64..1.5, yaw in -3.2f64..3.2,
        sx in -0.6f64..0.6, sy in -0.6f64..0.6, sz in 0.0f64..1.4,
        theta in 0.0f64..std::f64::consts::PI, phi in 0.0f64..std::f64::consts::TAU,
        radius in 0.001f64..0.05,
    ) {
        let (h, frame) = ([0.2, 0.1, 0.05], Frame::new([0.0, 0.0, 0.7], [roll, pitch, yaw]));
        let mut obj = String::new();
        for x in [-h[0], h[0]] { for y in [-h[1], h[1]] { for z in [-h[2], h[2]] { obj.push_str(&format!("v {x} {y} {z}\n")); } } }
        // Vertices 1..8 by (x, y, z) bits; two triangles per face.
        for f in ["1 3 4 2", "5 6 8 7", "1 2 6 5", "3 7 8 4", "1 5 7 3", "2 4 8 6"] {
            let v: Vec<&str> = f.split(' ').collect();
            obj.push_str(&format!("f {} {} {}\nf {} {} {}\n", v[0], v[1], v[2], v[0], v[2], v[3]));
        }
        let data = seqasub::mesh::parse("box.obj", obj.as_bytes()).expect("a box");
        let mesh = Solid::Mesh { frame, mesh: seqasub::kernels::ParryMesh::of(&data).expect("parry accepts it"), scale: 1.0 };
        let solid = Solid::Box { frame, half: h };
        let s = Segment { start: point([sx, sy, sz]), direction: unit(theta, phi), max_length: 2.0, guard: Guard::Contact };
        // From outside the box (a mesh is a surface: from inside it touches the walls).
        prop_assume!(solid.contact(radius, &Segment { max_length: 0.0, ..s }).is_none());
        let (a, b) = (mesh.contact(radius, &s), solid.contact(radius, &s));
        match (a, b) {
            // The mesh's edge and corner touches against the box's closed form, to 1e-6.
            (Some(a), Some(b)) => prop_assert!((a - b).abs() < 1e-6, "mesh {} vs box {}", a, b),
            (a, b) => prop_assert_eq!(a, b),
        }
    }
}

/// A 40 x 20 x 10 cm box centred at 0.7 m, yawed, in four forms: the upright box (the closed
/// form), the same box turned upside down (the general path), the convex hull of its corners, and
/// its mesh of 12 triangles.
fn one_box_four_ways(yaw: f64) -> Vec<Solid> {
    let h = [0.2, 0.1, 0.05];
    let upright = Frame::new([0.0, 0.0, 0.7], [0.0, 0.0, yaw]);
    let flipped = Frame::new([0.0, 0.0, 0.7], [std::f64::consts::PI, 0.0, yaw]);
    let mut corners = Vec::new();
    let mut obj = String::new();
    for x in [-h[0], h[0]] {
        for y in [-h[1], h[1]] {
            for z in [-h[2], h[2]] {
                corners.push(point([x, y, z]));
                obj.push_str(&format!("v {x} {y} {z}\n"));
            }
        }
    }
    for f in ["1 3 4 2", "5 6 8 7", "1 2 6 5", "3 7 8 4", "1 5 7 3", "2 4 8 6"] {
        let v: Vec<&str> = f.split(' ').collect();
        obj.push_str(&format!("f {} {} {}\nf {} {} {}\n", v[0], v[1], v[2], v[0], v[2], v[3]));
    }
    let hull = ConvexPolyhedron::from_convex_hull(&corners).expect("a box's hull");
    let data = seqasub::mesh::parse("box.obj", obj.as_bytes()).expect("a box");
    vec![
        Solid::Box {
            frame: upright,
            half: h,
        },
        Solid::Box {
            frame: flipped,
            half: h,
        },
        Solid::Convex {
            frame: upright,
            hull: Arc::new(hull),
            bound: (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt(),
        },
        Solid::Mesh {
            frame: upright,
            mesh: seqasub::kernels::ParryMesh::of(&data).expect("parry accepts it"),
            scale: 1.0,
        },
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, rng_seed: RngSeed::Fixed(1), ..ProptestConfig::default() })]

    /// The press and the release offset act across the edge, for every solid kind: a slide on
    /// the box's top releases where its centre leaves the top's outline grown by the press's
    /// reach and the offset, `(reach + offset) / cos(angle)` past the edge along a slide that
    /// crosses it at an angle. The general path (the flipped box, the hull, the mesh) finds
    /// where the closed form does, to 10 um, and the closed form is the geometry's edge plus
    /// that much on a crossing of the long side's interior.
    #[test]
    fn offsets_act_across_the_edge_on_every_solid_kind(
        yaw in -3.2f64..3.2, heading in 0.0f64..std::f64::consts::TAU,
        ox in -0.15f64..0.15, oy in -0.07f64..0.07, press in 0.0f64..0.004, offset in 0.0f64..0.01,
    ) {
        let radius = 0.01;
        let shift = Shift { reach: (radius * radius - (radius - press) * (radius - press)).sqrt(), release: offset, contact: 0.0, depth: radius - press };
        let (c, s) = (yaw.cos(), yaw.sin());
        let start = point([ox * c - oy * s, ox * s + oy * c, 0.75 + radius]);
        let direction = Vector::new(heading.cos(), heading.sin(), 0.0);
        let slide = Segment { start, direction, max_length: 1.0, guard: Guard::Release };
        let release = |solid: &Solid, shift: Shift| {
            World { solids: vec![solid.clone()], floor: None, shift }.view().observe(radius, &slide).map(|o| o.distance)
        };
        let solids = one_box_four_ways(yaw);
        let closed = release(&solids[0], shift).expect("a release within 1 m");
        for solid in &solids[1..] {
            let general = release(solid, shift).expect("a release within 1 m");
            prop_assert!((general - closed).abs() < 1e-5, "{:?}: {} against the closed form's {}", solid, general, closed);
        }
        // Crossing the long side (local y = +-0.1) away from the corners: the edge plus the
        // grown reach over the cosine of the crossing angle.
        let edge = release(&solids[0], Shift::default()).expect("an edge");
        let local = heading - yaw;
        let across = local.sin().abs();
        let crossing_x = ox + edge * local.cos();
        if across > 0.3 && crossing_x.abs() < 0.2 - 0.05 {
            let expected = edge + (shift.reach + offset) / across;
            prop_assert!((closed - expected).abs() < 1e-6, "{} against {}", closed, expected);
        }
    }

    /// A ball overlaps a box the same whether the box is the closed form, its hull or its mesh
    /// (whose faces, as `one_box_four_ways` writes them, wind inwards), deep inside included:
    /// a centre inside the mesh farther than the radius from every face once did not count.
    #[test]
    fn a_ball_overlaps_a_mesh_as_it_does_the_box_inside_included(
        yaw in -3.2f64..3.2, px in -0.3f64..0.3, py in -0.2f64..0.2, pz in 0.6f64..0.8, radius in 0.001f64..0.05,
    ) {
        let p = [px, py, pz];
        let solids = one_box_four_ways(yaw);
        // Away from the boundary of the grown box, where rounding may decide either way.
        let (c, s) = (yaw.cos(), yaw.sin());
        let local = [px * c + py * s, -px * s + py * c, pz - 0.7];
        let h = [0.2, 0.1, 0.05];
        let outside = [0, 1, 2].map(|k| (local[k].abs() - h[k]).max(0.0));
        let gap = (outside[0].powi(2) + outside[1].powi(2) + outside[2].powi(2)).sqrt();
        prop_assume!((gap - radius).abs() > 1e-6);
        let expected = solids[0].overlaps_ball(p, radius);
        prop_assert_eq!(expected, gap < radius);
        for solid in &solids[1..] {
            prop_assert_eq!(solid.overlaps_ball(p, radius), expected, "{:?} at {:?}, radius {}", solid, p, radius);
        }
    }

    /// The contact offset acts normal to the surface: a touch on the box's top at an angle from
    /// the vertical fires `offset / cos(angle)` later than the geometry's, on every solid kind.
    #[test]
    fn the_contact_offset_acts_normal_to_the_surface(
        yaw in -3.2f64..3.2, tilt in 0.0f64..1.0, heading in 0.0f64..std::f64::consts::TAU,
        offset in -0.004f64..0.004, ox in -0.1f64..0.1, oy in -0.05f64..0.05,
    ) {
        let radius = 0.01;
        let direction = Vector::new(tilt.sin() * heading.cos(), tilt.sin() * heading.sin(), -tilt.cos());
        // Aimed at a point of the top well inside its outline, from 30 cm away.
        let (c, s) = (yaw.cos(), yaw.sin());
        let aim = [ox * c - oy * s, ox * s + oy * c, 0.75 + radius];
        let start = point([aim[0] - 0.3 * direction.x, aim[1] - 0.3 * direction.y, aim[2] - 0.3 * direction.z]);
        let touch = Segment { start, direction, max_length: 1.0, guard: Guard::Contact };
        let shift = Shift { contact: offset, depth: radius, ..Shift::default() };
        for solid in one_box_four_ways(yaw) {
            let world = |shift| World { solids: vec![solid.clone()], floor: None, shift };
            let plain = world(Shift::default()).view().observe(radius, &touch).expect("a touch").distance;
            let shifted = world(shift).view().observe(radius, &touch).expect("a touch").distance;
            prop_assert!((plain - 0.3).abs() < 1e-6, "{:?}: {}", solid, plain);
            prop_assert!((shifted - plain - offset / tilt.cos()).abs() < 1e-6, "{:?}: {} against {}", solid, shifted - plain, offset / tilt.cos());
        }
    }
}
