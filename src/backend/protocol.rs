//! The JSON Lines protocol between seqasub and an external bridge process (`docs/protocol.md`).
//! One JSON object per line, tagged by `"type"`. Version 1.

use crate::tree::Guard;
use serde::{Deserialize, Serialize};

/// The protocol version this seqasub speaks.
pub const PROTOCOL_VERSION: u32 = 1;

/// The transfer part of a request: a free motion between two points.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Transfer {
    pub from: [f64; 3],
    pub to: [f64; 3],
}

/// The guarded part of a request.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Motion {
    pub start: [f64; 3],
    pub direction: [f64; 3],
    pub max_length: f64,
    pub guard: GuardName,
    pub speed: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GuardName {
    Contact,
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

/// Messages from seqasub to the bridge.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Request {
    Hello {
        protocol: u32,
        client: String,
    },
    Execute {
        id: u64,
        step: usize,
        transfer: Transfer,
        motion: Motion,
    },
    Goal {
        id: u64,
        target: [f64; 3],
    },
    Shutdown,
}

/// Messages from the bridge to seqasub.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Reply {
    Hello {
        protocol: u32,
        #[serde(default)]
        bridge: String,
        #[serde(default)]
        capabilities: Vec<String>,
    },
    Observation {
        id: u64,
        fired: bool,
        #[serde(default)]
        distance: Option<f64>,
        end: [f64; 3],
        #[serde(default)]
        contact_point: Option<[f64; 3]>,
        #[serde(default)]
        force: Option<f64>,
    },
    Reached {
        id: u64,
        reached: [f64; 3],
    },
    Error {
        #[serde(default)]
        id: Option<u64>,
        message: String,
    },
}
