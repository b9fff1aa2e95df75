//! The JSON Lines protocol between seqasub and an external bridge process (`docs/protocol.md`).
//! One JSON object per line, tagged by `"type"`. Version 2; a bridge of version 1 is still
//! understood.

use seqasub_lang::tree::Guard;
use serde::{Deserialize, Serialize};

/// The newest protocol version this seqasub speaks.
pub const PROTOCOL_VERSION: u32 = 2;
/// Every version this seqasub speaks; a bridge answers with one of them.
pub const PROTOCOL_VERSIONS: [u32; 2] = [1, 2];

/// The probe as the handshake describes it (version 2).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProbeInfo {
    /// The ball's radius (m).
    pub radius: f64,
    /// How far it presses into a surface it slides on (m), when stated.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub press: Option<f64>,
    /// The length added to every release's distance (m), when stated (seqasub states it when the
    /// hierarchy's `release offset` is a constant).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub release_offset: Option<f64>,
    /// The length added to every contact's distance (m), when stated.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact_offset: Option<f64>,
}

/// How far (m) the radius, the press and the offsets of the bridge's probe may differ from the
/// hierarchy's before they are a mismatch.
pub const PROBE_TOLERANCE: ProbeInfo = ProbeInfo {
    radius: 5e-4,
    press: Some(1e-4),
    release_offset: Some(5e-4),
    contact_offset: Some(5e-4),
};

impl ProbeInfo {
    /// How `bridge`'s probe differs from this one (the hierarchy's), in words, one line a
    /// quantity both state: those more than `PROBE_TOLERANCE` apart, or not finite.
    pub fn mismatches(&self, bridge: &ProbeInfo) -> Vec<String> {
        let mut out = Vec::new();
        let mut check = |what: &str, ours: Option<f64>, theirs: Option<f64>, tolerance: Option<f64>| {
            if let (Some(ours), Some(theirs), Some(tolerance)) = (ours, theirs, tolerance)
                && (!theirs.is_finite() || (theirs - ours).abs() > tolerance)
            {
                out.push(format!(
                    "the bridge's probe has {what} of {:.2} mm, the hierarchy's {:.2} mm: more than {} mm apart",
                    theirs * 1000.0,
                    ours * 1000.0,
                    tolerance * 1000.0
                ));
            }
        };
        check(
            "a radius",
            Some(self.radius),
            Some(bridge.radius),
            Some(PROBE_TOLERANCE.radius),
        );
        check("a press", self.press, bridge.press, PROBE_TOLERANCE.press);
        check(
            "a release offset",
            self.release_offset,
            bridge.release_offset,
            PROBE_TOLERANCE.release_offset,
        );
        check(
            "a contact offset",
            self.contact_offset,
            bridge.contact_offset,
            PROBE_TOLERANCE.contact_offset,
        );
        out
    }
}

/// The transfer part of a request: a free motion between two points.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Transfer {
    /// Where the probe is (m).
    pub from: [f64; 3],
    /// Where the guarded motion starts (m).
    pub to: [f64; 3],
    /// The waypoints seqasub planned between them, lifted over every object the belief holds
    /// (absent: the straight segment is clear in the belief).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub via: Vec<[f64; 3]>,
}

/// The guarded part of a request.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Motion {
    /// Where it starts (m).
    pub start: [f64; 3],
    /// Its unit direction.
    pub direction: [f64; 3],
    /// The longest it may go (m).
    pub max_length: f64,
    /// What stops it.
    pub guard: GuardName,
    /// Its speed (m/s).
    pub speed: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
/// A guard as the protocol spells it (`"contact"`, `"release"`).
pub enum GuardName {
    /// Stop at the first contact.
    Contact,
    /// Stop when the support slid on is lost.
    Release,
}

impl From<Guard> for GuardName {
    fn from(g: Guard) -> GuardName {
        match g {
            Guard::Contact => GuardName::Contact,
            Guard::Release => GuardName::Release,
        }
    }
}

impl From<GuardName> for Guard {
    fn from(g: GuardName) -> Guard {
        match g {
            GuardName::Contact => Guard::Contact,
            GuardName::Release => Guard::Release,
        }
    }
}

/// What a bridge gets in an `execute` request, as the engine's motion.
impl From<Motion> for crate::motion::Motion {
    fn from(m: Motion) -> crate::motion::Motion {
        crate::motion::Motion {
            start: m.start,
            direction: m.direction,
            max_length: m.max_length,
            guard: m.guard.into(),
            speed: m.speed,
            noise: None,
            miss: None,
            on_surface: false,
        }
    }
}

impl Request {
    /// The `execute` request for step `step`: the trajectory's transfer and guarded motion.
    pub fn execute(id: u64, step: usize, t: &crate::motion::Trajectory) -> Request {
        Request::Execute {
            id,
            step,
            transfer: Transfer {
                from: t.from,
                to: t.start,
                via: {
                    let path = t.transfer_path();
                    path[1..path.len() - 1].to_vec()
                },
            },
            motion: Motion {
                start: t.start,
                direction: t.direction,
                max_length: t.max_length,
                guard: t.guard.into(),
                speed: t.speed,
            },
        }
    }
}

/// Messages from seqasub to the bridge.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Request {
    /// The handshake.
    Hello {
        /// The newest protocol version seqasub speaks.
        protocol: u32,
        /// `seqasub VERSION`.
        client: String,
        /// Every version seqasub speaks (version 2).
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        versions: Vec<u32>,
        /// The probe the hierarchy assumes (version 2).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        probe: Option<ProbeInfo>,
        /// The guards the hierarchy's motions use (version 2).
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        guards: Vec<GuardName>,
    },
    /// Execute one primitive action.
    Execute {
        /// The request's id; the reply carries it back.
        id: u64,
        /// The run's step, counted from 1.
        step: usize,
        /// The free motion to the start.
        transfer: Transfer,
        /// The guarded motion.
        motion: Motion,
    },
    /// Move to the goal.
    Goal {
        /// The request's id.
        id: u64,
        /// Where to go (m).
        target: [f64; 3],
    },
    /// The run is over: exit.
    Shutdown,
}

impl Reply {
    /// An `observation` as the request id it answers and the interpreter's [`Observation`](crate::motion::Observation);
    /// any other reply is given back (by value: one reply a step, matched at once).
    #[allow(clippy::result_large_err)]
    pub fn into_observation(self) -> Result<(u64, crate::motion::Observation), Reply> {
        match self {
            Reply::Observation {
                id,
                fired,
                distance,
                end,
                contact_point,
                force,
                blocked,
                outcome,
                normal,
            } => Ok((
                id,
                crate::motion::Observation {
                    fired,
                    distance,
                    end,
                    force,
                    blocked,
                    outcome,
                    contact_point,
                    normal,
                    collision: None,
                },
            )),
            other => Err(other),
        }
    }
}

/// Messages from the bridge to seqasub.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Reply {
    /// The handshake's answer.
    Hello {
        /// The protocol version the bridge speaks.
        protocol: u32,
        /// The bridge's name and version.
        #[serde(default)]
        bridge: String,
        /// What it can execute (`contact`, `release`).
        #[serde(default)]
        capabilities: Vec<String>,
        /// The robot's real probe, if the bridge knows it (version 2).
        #[serde(default)]
        probe: Option<ProbeInfo>,
        /// Where the probe's centre is now (m), if the bridge knows (version 2).
        #[serde(default)]
        at: Option<[f64; 3]>,
        /// The contact force (N) above which the robot stops itself, if it has one: an
        /// observation above it ends the run as a fault.
        #[serde(default)]
        force_limit: Option<f64>,
    },
    /// What the sensor felt during an `execute`.
    Observation {
        /// The request's id.
        id: u64,
        /// Whether the guard fired.
        fired: bool,
        /// How far along the motion it fired (m).
        #[serde(default)]
        distance: Option<f64>,
        /// Where the probe's centre stopped (m).
        end: [f64; 3],
        /// Where the contact was, if the robot knows.
        #[serde(default)]
        contact_point: Option<[f64; 3]>,
        /// The contact force, if measured (N).
        #[serde(default)]
        force: Option<f64>,
        /// For `release`: the slide ran into something rather than losing its support.
        #[serde(default)]
        blocked: bool,
        /// How the motion ended (version 2): `contact`, `released`, `blocked` or `none`.
        #[serde(default)]
        outcome: Option<crate::motion::Outcome>,
        /// The surface's unit normal at the contact, if the robot knows (version 2).
        #[serde(default)]
        normal: Option<[f64; 3]>,
    },
    /// The robot cannot do the motion of an `execute` or `goal` (reach, IK, safety; version 2).
    Infeasible {
        /// The request's id.
        id: u64,
        /// Why, in words.
        #[serde(default)]
        reason: String,
        /// Where the probe's centre is now (m), when the robot moved before it refused: the next
        /// transfer starts there.
        #[serde(default)]
        at: Option<[f64; 3]>,
    },
    /// The answer to `goal`.
    Reached {
        /// The request's id.
        id: u64,
        /// Where the probe's centre ended (m).
        reached: [f64; 3],
    },
    /// The bridge could not do what was asked.
    Error {
        /// The request's id, if the error is about one.
        #[serde(default)]
        id: Option<u64>,
        /// What went wrong.
        message: String,
    },
}
