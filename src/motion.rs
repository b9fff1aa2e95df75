//! One family of types for one motion: a [`Motion`] (a guarded straight motion, what a sampler
//! draws), a [`Trajectory`] (the transfer from where the probe is, then the motion: what a backend
//! executes and the log records), and what a backend answers ([`Observation`], [`GoalReport`]).
//! Geometry (`world::Segment`), the protocol's messages and the log all convert from these, here.

use crate::math::{point, vector};
use crate::world::Segment;
use seqasub_lang::tree::Guard;
use serde::{Deserialize, Serialize};

/// A guarded straight motion: from `start` along the unit `direction` until the guard fires or
/// `max_length` is travelled. A lower-level task's candidate actions are motions.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Motion {
    /// Where the motion starts (m).
    pub start: [f64; 3],
    /// The unit direction.
    pub direction: [f64; 3],
    /// The longest the motion may go (m).
    pub max_length: f64,
    /// What stops it.
    pub guard: Guard,
    /// Its speed (m/s).
    pub speed: f64,
    /// Its sensor noise (m) when its task gives its own (`sensor { noise .. }`), else the probe's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub noise: Option<f64>,
    /// Its miss probability when its task gives its own, else the probe's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub miss: Option<f64>,
    /// Its start is meant to lie on a surface (`trajectory::starts_on_surface`: read from where a
    /// task touched, or a slide's): the planner holds it only to lie in no solid, not to the
    /// clearance.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub on_surface: bool,
}

impl Motion {
    /// The point `distance` along the motion.
    pub fn point_at(&self, distance: f64) -> [f64; 3] {
        point_at(self.start, self.direction, distance)
    }

    /// The motion as geometry (for seqasub's own benchmarks).
    #[doc(hidden)]
    pub fn segment(&self) -> Segment {
        Segment {
            start: point(self.start),
            direction: vector(self.direction),
            max_length: self.max_length,
            guard: self.guard,
        }
    }
}

fn point_at(start: [f64; 3], direction: [f64; 3], distance: f64) -> [f64; 3] {
    [
        start[0] + direction[0] * distance,
        start[1] + direction[1] * distance,
        start[2] + direction[2] * distance,
    ]
}

/// One primitive action as explicit geometry: a transfer from `from` to `start` (straight, or
/// lifted to the height `lift` over what the belief holds, `world::transfer_path`), then a
/// straight guarded motion along `direction` of at most `max_length`. Its fields are the log's.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    /// Where the probe's centre is before the transfer (m).
    pub from: [f64; 3],
    /// Where the guarded motion starts (m).
    pub start: [f64; 3],
    /// The motion's unit direction.
    pub direction: [f64; 3],
    /// The longest the motion may go (m).
    pub max_length: f64,
    /// What stops it.
    pub guard: Guard,
    /// Its speed (m/s).
    pub speed: f64,
    /// The height the transfer is lifted to (m); absent from logs when it is straight.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lift: Option<f64>,
    /// Where the transfer first backs out to, along the last motion (m); absent when it does not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub retreat: Option<[f64; 3]>,
    /// The motion's sensor noise (m) when its task gives its own; absent when it is the probe's.
    /// The simulator draws its noise with it; it is not sent to a bridge.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub noise: Option<f64>,
    /// The motion's miss probability when its task gives its own; absent when it is the probe's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub miss: Option<f64>,
    /// The start lies on a surface (`Motion::on_surface`); absent when it is not. It is
    /// not sent to a bridge.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub on_surface: bool,
}

impl Trajectory {
    /// The straight transfer from `from`, then `motion`.
    pub fn new(from: [f64; 3], motion: &Motion) -> Trajectory {
        Trajectory::planned(from, motion, crate::world::TransferPlan::default())
    }

    /// The transfer from `from` flown as `plan` says, then `motion`.
    pub fn planned(from: [f64; 3], motion: &Motion, plan: crate::world::TransferPlan) -> Trajectory {
        Trajectory {
            from,
            start: motion.start,
            direction: motion.direction,
            max_length: motion.max_length,
            guard: motion.guard,
            speed: motion.speed,
            lift: plan.lift,
            retreat: plan.retreat,
            noise: motion.noise,
            miss: motion.miss,
            on_surface: motion.on_surface,
        }
    }

    /// How the transfer is flown.
    pub fn transfer_plan(&self) -> crate::world::TransferPlan {
        crate::world::TransferPlan {
            lift: self.lift,
            retreat: self.retreat,
        }
    }

    /// The transfer's waypoints, `from` first and `start` last.
    pub fn transfer_path(&self) -> Vec<[f64; 3]> {
        crate::world::transfer_path(self.from, self.start, self.transfer_plan())
    }

    /// The length of the transfer (m).
    pub fn transfer_length(&self) -> f64 {
        crate::world::transfer_length(self.from, self.start, self.transfer_plan())
    }

    /// The guarded part.
    pub fn motion(&self) -> Motion {
        Motion {
            start: self.start,
            direction: self.direction,
            max_length: self.max_length,
            guard: self.guard,
            speed: self.speed,
            noise: self.noise,
            miss: self.miss,
            on_surface: self.on_surface,
        }
    }

    /// The point `distance` along the guarded part.
    pub fn point_at(&self, distance: f64) -> [f64; 3] {
        point_at(self.start, self.direction, distance)
    }
}

/// How a guarded motion ended, as a bridge of protocol version 2 may say it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// A `contact` motion touched a surface.
    Contact,
    /// A `release` motion lost the surface it slid on.
    Released,
    /// A `release` motion ran into something.
    Blocked,
    /// The guard did not fire within the motion's length.
    None,
}

/// What the sensor reported for one guarded motion.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Observation {
    /// Whether the guard fired before the motion's end.
    pub fired: bool,
    /// Distance along the motion at which it fired (m).
    pub distance: Option<f64>,
    /// Where the probe (its centre) stopped.
    pub end: [f64; 3],
    /// Contact force, if the backend measures one (N).
    pub force: Option<f64>,
    /// A slide (`until release`) that ran into something rather than losing its support. Absent
    /// from logs and replies when false.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub blocked: bool,
    /// How the motion ended, when the bridge says (protocol version 2); it agrees with `fired`
    /// and `blocked`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outcome: Option<Outcome>,
    /// Where the contact was, when the bridge knows (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact_point: Option<[f64; 3]>,
    /// The surface's unit normal at the contact, when the bridge knows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub normal: Option<[f64; 3]>,
    /// The transfer to the motion's start ran into something (the simulator's truth): where, and
    /// on which leg. Absent when it did not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub collision: Option<Collision>,
}

/// A contact that was not a guard's: an unguarded transfer ran into a solid or the floor.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Collision {
    /// Which leg of the transfer.
    pub leg: Leg,
    /// Where the probe's centre was when it touched (m).
    pub at: [f64; 3],
}

/// A leg of a transfer (`world::transfer_path`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Leg {
    /// The straight transfer.
    Straight,
    /// The retreat along the last motion.
    Retreat,
    /// The rise to the crossing height.
    Lift,
    /// The crossing at that height.
    Crossing,
    /// The descent to the start.
    Descent,
}

impl Leg {
    /// The `index`th leg of a transfer with these many waypoints, retreating first or not.
    pub fn of(index: usize, waypoints: usize, retreat: bool) -> Leg {
        let retreat = usize::from(retreat);
        if index < retreat {
            Leg::Retreat
        } else if waypoints == 2 + retreat {
            // Not lifted: straight on from where the retreat ended.
            Leg::Straight
        } else if index == retreat {
            Leg::Lift
        } else if index == retreat + 1 {
            Leg::Crossing
        } else {
            Leg::Descent
        }
    }
}

impl std::fmt::Display for Leg {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Leg::Straight => "the straight transfer",
            Leg::Retreat => "the retreat",
            Leg::Lift => "the lift",
            Leg::Crossing => "the crossing",
            Leg::Descent => "the descent",
        })
    }
}

impl Observation {
    /// The outcome as the likelihood uses it (`world::Outcome::value`): the distance, offset when
    /// the slide was blocked; `INFINITY` when the guard did not fire.
    pub fn value(&self) -> f64 {
        match (self.fired, self.distance) {
            (true, Some(d)) => crate::world::Outcome {
                distance: d,
                blocked: self.blocked,
            }
            .value(),
            _ => f64::INFINITY,
        }
    }
}

/// What a backend reports after the goal motion.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GoalReport {
    /// Where the probe's centre ended (m).
    pub reached: [f64; 3],
}
