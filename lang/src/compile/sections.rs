//! The sections' pass: `probe`, a task's `sensor` and `belief`, their fields checked against the
//! table of words, their values lowered and defaulted.

use super::*;

impl<'a> Compiler<'a> {
    pub(super) fn probe(&mut self, section: &'a ast::Section) -> Option<Probe> {
        let fields = self.fields("probe", &section.fields, PROBE_FIELDS);
        let mut missing = false;
        for (field, example) in [
            ("ball", "ball 1 cm"),
            ("noise", "noise 2 mm"),
            ("home", "home [0, 0, 1.3 m]"),
        ] {
            if !fields.contains_key(field) {
                self.report(
                    Problem::MissingField {
                        owner: "the probe".into(),
                        field,
                        example: example.to_string(),
                    },
                    section.keyword,
                );
                missing = true;
            }
        }
        let radius = fields
            .get("ball")
            .and_then(|e| self.positive(e, "the probe's radius", Dim::LENGTH));
        let noise = fields
            .get("noise")
            .and_then(|e| self.positive(e, "the sensor noise", Dim::LENGTH));
        let miss = match fields.get("miss") {
            Some(e) => self.miss(e),
            None => Some(0.01),
        };
        let home = fields
            .get("home")
            .and_then(|e| self.const_vec3(e, "the probe's home", Dim::LENGTH));
        let speed = match fields.get("speed") {
            Some(e) => self.positive(e, "the probe's speed", Dim::SPEED),
            None => Some(0.1),
        };
        let press = match fields.get("press") {
            Some(e) => match (self.constant(e, "the press", Dim::LENGTH), radius) {
                (Some(d), Some(r)) if !(0.0..r).contains(&d) => self.fail(
                    Problem::OutOfRange {
                        what: "the press",
                        value: d,
                        range: "[0, the ball's radius)".into(),
                    },
                    e.span,
                ),
                (d, _) => d,
            },
            None => Some(0.0),
        };
        let clearance = match fields.get("clearance") {
            Some(e) => self.in_range(e, "the clearance", Dim::LENGTH, (0.0, 1.0, "[0, 1 m]"), true, true),
            None => Some(Probe::DEFAULT_CLEARANCE),
        };
        let mut offset = |key: &str, what: &'static str| match fields.get(key) {
            Some(e) => self.scalar(e, what, Dim::LENGTH),
            None => Some(Expr::Const(0.0)),
        };
        let release_offset = offset("release offset", "the release offset");
        let contact_offset = offset("contact offset", "the contact offset");
        if missing {
            return None;
        }
        Some(Probe {
            radius: radius?,
            noise: noise?,
            miss: miss?,
            press: press?,
            release_offset: release_offset?,
            contact_offset: contact_offset?,
            home: home?,
            speed: speed?,
            clearance: clearance?,
        })
    }

    /// A miss probability, in [0, 0.5).
    pub(super) fn miss(&mut self, e: &'a ast::Expr) -> Option<f64> {
        self.in_range(
            e,
            "the miss probability",
            Dim::NONE,
            (0.0, 0.5, "[0, 0.5)"),
            true,
            false,
        )
    }

    /// A task's `sensor { noise .. miss .. }`: each given one checked as the probe's is.
    pub(super) fn task_sensor(&mut self, fields: &'a [ast::Field]) -> (Option<f64>, Option<f64>) {
        let fields = self.fields("sensor", fields, SENSOR_FIELDS);
        let noise = fields
            .get("noise")
            .and_then(|e| self.positive(e, "the sensor noise", Dim::LENGTH));
        let miss = fields.get("miss").and_then(|e| self.miss(e));
        (noise, miss)
    }

    pub(super) fn belief(&mut self, section: Option<&'a ast::Section>) -> Option<BeliefSettings> {
        let fields = match section {
            Some(s) => self.fields("belief", &s.fields, BELIEF_FIELDS),
            None => HashMap::new(),
        };
        let particles = match fields.get("particles") {
            Some(e) => self.count(e, "the particle count", MAX_PARTICLES).map(|n| n as usize),
            None => Some(1000),
        };
        let resample_ess = match fields.get("resample when ess <") {
            Some(e) => self.in_range(
                e,
                "the resampling threshold",
                Dim::NONE,
                (0.0, 1.0, "(0, 1]"),
                false,
                true,
            ),
            None => Some(0.5),
        };
        let jitter = match fields.get("jitter") {
            Some(e) => self.in_range(e, "the jitter", Dim::NONE, (0.0, 2.0, "[0, 2]"), true, true),
            None => Some(1.0),
        };
        let seed = match fields.get("seed") {
            Some(e) => {
                let v = self.constant(e, "the seed", Dim::NONE);
                match v {
                    Some(v) if v.fract() != 0.0 => self.fail(
                        Problem::NotInteger {
                            what: "the seed",
                            value: v,
                        },
                        e.span,
                    ),
                    Some(v) if v < 0.0 => self.fail(
                        Problem::OutOfRange {
                            what: "the seed",
                            value: v,
                            range: "[0, 2^53]".into(),
                        },
                        e.span,
                    ),
                    Some(v) if v > MAX_SEED as f64 => self.fail(
                        Problem::OverLimit {
                            what: "the seed",
                            value: v,
                            limit: MAX_SEED,
                        },
                        e.span,
                    ),
                    Some(v) => Some(Some(v as u64)),
                    None => None,
                }
            }
            None => Some(None),
        };
        Some(BeliefSettings {
            particles: particles?,
            resample_ess: resample_ess?,
            jitter: jitter?,
            seed: seed?,
        })
    }

    // ------------------------------------------------------------ tasks
}
