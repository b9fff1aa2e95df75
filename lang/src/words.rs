//! The language's words in one table: the kinds of solid and their fields, the fields of the
//! `probe`, a task's `sensor` and the `belief`, the units, the functions and every other keyword.
//! The compiler checks fields against these lists, the parser's messages name them, the language
//! server completes them ([`all`]), and `tests/docs.rs` holds `docs/language.md`'s tables and the
//! grammar's list of solid kinds to them.

/// A kind of solid: its word, the fields it takes (in the order the reference lists them), and
/// the fields it needs, each with an example for the diagnostic that asks for it.
#[derive(Clone, Copy, Debug)]
pub struct SolidWords {
    /// The kind as written: `box`, `cylinder`, ...
    pub word: &'static str,
    /// Every field it takes.
    pub fields: &'static [&'static str],
    /// The fields it needs, each with an example.
    pub required: &'static [(&'static str, &'static str)],
}

/// The angles every posed solid takes.
const ANGLES: [&str; 3] = ["roll", "pitch", "yaw"];

/// The kinds of solid (the floor, `floor at H`, is not a solid).
pub const SOLIDS: &[SolidWords] = &[
    SolidWords {
        word: "box",
        fields: &["center", "size", ANGLES[0], ANGLES[1], ANGLES[2], "wall"],
        required: &[("center", "center [0, 0, 0.7 m]"), ("size", "size [1 m, 1 m, 4 cm]")],
    },
    SolidWords {
        word: "cylinder",
        fields: &["center", "radius", "height", ANGLES[0], ANGLES[1], ANGLES[2], "wall"],
        required: &[
            ("center", "center [0, 0, 0.75 m]"),
            ("radius", "radius 4 cm"),
            ("height", "height 10 cm"),
        ],
    },
    SolidWords {
        word: "capsule",
        fields: &["center", "radius", "length", ANGLES[0], ANGLES[1], ANGLES[2]],
        required: &[
            ("center", "center [0, 0, 0.75 m]"),
            ("radius", "radius 2 cm"),
            ("length", "length 10 cm"),
        ],
    },
    SolidWords {
        word: "sphere",
        fields: &["center", "radius"],
        required: &[("center", "center [0, 0, 0.75 m]"), ("radius", "radius 4 cm")],
    },
    SolidWords {
        word: "convex",
        fields: &["points", "center", ANGLES[0], ANGLES[1], ANGLES[2]],
        required: &[("points", "points [[0, 0, 0], [1 cm, 0, 0], [0, 1 cm, 0], [0, 0, 1 cm]]")],
    },
    SolidWords {
        word: "mesh",
        fields: &["file", "scale", "center", ANGLES[0], ANGLES[1], ANGLES[2]],
        required: &[("file", "file \"assets/bracket.obj\"")],
    },
];

/// The solid kind written `word`.
pub fn solid(word: &str) -> Option<&'static SolidWords> {
    SOLIDS.iter().find(|s| s.word == word)
}

/// The fields of `probe { }`.
pub const PROBE_FIELDS: &[&str] = &[
    "ball",
    "noise",
    "miss",
    "press",
    "release offset",
    "contact offset",
    "home",
    "speed",
    "clearance",
];

/// The fields of a task's `sensor { }`.
pub const SENSOR_FIELDS: &[&str] = &["noise", "miss"];

/// The fields of `belief { }`.
pub const BELIEF_FIELDS: &[&str] = &["particles", "resample when ess <", "jitter", "seed"];

/// The physical dimension a unit measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnitDimension {
    /// Metres.
    Length,
    /// Radians.
    Angle,
    /// Seconds.
    Duration,
    /// Metres a second.
    Speed,
}

/// A unit: its word, its factor to SI, and its dimension.
#[derive(Clone, Copy, Debug)]
pub struct Unit {
    /// The unit as written after a number.
    pub word: &'static str,
    /// The factor that turns a number in the unit into SI.
    pub factor: f64,
    /// What it measures.
    pub dimension: UnitDimension,
}

const fn unit(word: &'static str, factor: f64, dimension: UnitDimension) -> Unit {
    Unit {
        word,
        factor,
        dimension,
    }
}

/// The units a number may carry.
pub const UNITS: &[Unit] = &[
    unit("m", 1.0, UnitDimension::Length),
    unit("cm", 0.01, UnitDimension::Length),
    unit("mm", 0.001, UnitDimension::Length),
    unit("deg", std::f64::consts::PI / 180.0, UnitDimension::Angle),
    unit("rad", 1.0, UnitDimension::Angle),
    unit("s", 1.0, UnitDimension::Duration),
    unit("m/s", 1.0, UnitDimension::Speed),
    unit("cm/s", 0.01, UnitDimension::Speed),
    unit("mm/s", 0.001, UnitDimension::Speed),
];

/// The unit written `word`.
pub fn unit_named(word: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|u| u.word == word)
}

/// The functions of expressions.
pub const FUNCTIONS: &[&str] = &["min", "max", "abs", "sqrt", "sin", "cos"];

/// The fields of a `frame`.
pub const FRAME_FIELDS: &[&str] = &["center", "roll", "pitch", "yaw"];

/// The top-level items.
pub const ITEMS: &[&str] = &["world", "probe", "belief", "root", "task", "let"];

/// What a `world { }` holds besides solids: parameters, correlations, constraints, frames,
/// conditional solids and the floor.
pub const WORLD_ITEMS: &[&str] = &["param", "correlate", "where", "frame", "when", "floor"];

/// The clauses of a task.
pub const TASK_CLAUSES: &[&str] = &[
    "children",
    "select",
    "goal",
    "localizes",
    "actions",
    "cost",
    "until",
    "sensor",
    "after",
];

/// The other words: of the world, the tasks' clauses, samplers, directions, guards, costs and
/// terminations.
pub const OTHER_WORDS: &[&str] = &[
    "param",
    "correlate",
    "where",
    "frame",
    "floor",
    "normal",
    "uniform",
    "categorical",
    "when",
    "in",
    "at",
    "localizes",
    "children",
    "select",
    "greedy",
    "pomdp",
    "horizon",
    "goal",
    "reach",
    "actions",
    "start",
    "move",
    "until",
    "within",
    "contact",
    "release",
    "sensor",
    "after",
    "cost",
    "unit",
    "time",
    "constant",
    "budget",
    "std",
    "entropy",
    "prob",
    "gain",
    "and",
    "or",
    "linspace",
    "grid",
    "estimate",
    "down",
    "up",
    "heading",
    "cone",
    "toward",
    "path_length",
    "expected_actions",
];

/// Every word of the language, once each, in the order of the tables above (for completion); a
/// field of several words (`release offset`) gives each of its words.
pub fn all() -> Vec<&'static str> {
    let mut words: Vec<&'static str> = Vec::new();
    let mut push = |field: &'static str| {
        for w in field
            .split(' ')
            .filter(|w| w.chars().all(|c| c.is_ascii_alphanumeric() || "_/".contains(c)))
        {
            if !words.contains(&w) {
                words.push(w);
            }
        }
    };
    ITEMS.iter().copied().for_each(&mut push);
    OTHER_WORDS.iter().copied().for_each(&mut push);
    for solid in SOLIDS {
        push(solid.word);
        solid.fields.iter().copied().for_each(&mut push);
    }
    PROBE_FIELDS.iter().copied().for_each(&mut push);
    BELIEF_FIELDS.iter().copied().for_each(&mut push);
    FUNCTIONS.iter().copied().for_each(&mut push);
    UNITS.iter().map(|u| u.word).for_each(&mut push);
    words
}

/// Words as a message lists them: `` `a`, `b`, `c` ``.
pub fn listed<'w>(words: impl IntoIterator<Item = &'w str>) -> String {
    words
        .into_iter()
        .map(|w| format!("`{w}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every item and keyword is a literal of the grammar (the fields of solids and sections are
    /// names the grammar takes and the compiler checks against this table); the grammar's solid
    /// kinds are the table's.
    #[test]
    fn every_word_is_the_grammars() {
        let grammar = include_str!("../../grammar/seqasub.pest");
        for w in ITEMS.iter().chain(OTHER_WORDS) {
            assert!(
                grammar.contains(&format!("\"{w}\"")) || ["estimate", "and", "or"].contains(w),
                "`{w}` is not in the grammar"
            );
        }
        let line = grammar
            .lines()
            .find(|l| l.starts_with("solid_kind = "))
            .expect("the grammar's solid_kind rule");
        // The alternatives before the word boundary (`~ !(ASCII_ALPHANUMERIC | "_")`).
        let alternatives = line.split(" ~ ").next().unwrap_or("");
        let kinds: Vec<&str> = alternatives.split('"').skip(1).step_by(2).collect();
        let table: Vec<&str> = SOLIDS.iter().map(|s| s.word).collect();
        assert_eq!(kinds, table, "the grammar's solid kinds, in the table's order");
        // A task's clauses are the grammar's `task_field` alternatives, in its order.
        let line = grammar
            .lines()
            .find(|l| l.starts_with("task_field = "))
            .expect("the grammar's task_field rule");
        let clauses: Vec<&str> = line
            .split(['{', '}', '|'])
            .skip(1)
            .map(str::trim)
            .filter(|w| !w.is_empty())
            .collect();
        assert_eq!(clauses, TASK_CLAUSES, "the grammar's task clauses");
        for w in WORLD_ITEMS {
            assert!(grammar.contains(&format!("\"{w}\"")), "`{w}` is not in the grammar");
        }
    }
}
