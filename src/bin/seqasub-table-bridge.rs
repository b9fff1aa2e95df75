//! The reference bridge: a process that speaks seqasub's JSON Lines protocol (`docs/protocol.md`)
//! and simulates a table world with sensor noise, knowing nothing of any hierarchy. The tests use
//! it as a real child process, including its fault modes.
//!
//! ```sh
//! seqasub run hierarchies/peg_in_hole.hier --backend process \
//!   --cmd "target/release/seqasub-table-bridge --table 0.01,-0.02,0.72,0.85,1.15 --seed 3"
//! ```

use clap::Parser;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use seqasub::backend::Outcome;
use seqasub::backend::protocol::{PROTOCOL_VERSION, ProbeInfo, Reply, Request};
use seqasub::kernels::{Shift, Solid, World};
use std::io::{BufRead, Write};

#[derive(Parser)]
#[command(about = "A simulated table world behind seqasub's process protocol")]
struct Args {
    /// The table: centre x, centre y, top height, width (x), length (y), and optionally yaw in degrees
    #[arg(long, default_value = "0,0,0.7,0.8,1.2")]
    table: String,
    /// Thickness of the table top (m)
    #[arg(long, default_value_t = 0.04)]
    thickness: f64,
    /// Probe radius (m)
    #[arg(long, default_value_t = 0.01)]
    radius: f64,
    /// Standard deviation of the reported distance (m)
    #[arg(long, default_value_t = 0.002)]
    noise: f64,
    /// How far the ball presses into the table when it slides (m): a release is reported
    /// sqrt(r^2 - (r - press)^2) past the edge, as a real pressed ball loses contact
    #[arg(long, default_value_t = 0.0)]
    press: f64,
    /// A bias of the contact sensor (m): every touch is reported this much farther along the
    /// motion (negative: earlier), the ball still stopping on the surface
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    contact_offset: f64,
    /// Seed of the noise; step k's noise depends on the seed and k only
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Wait this long before each reply (ms)
    #[arg(long, default_value_t = 0)]
    delay_ms: u64,
    /// Fault: exit with status 3 instead of answering request K + 1
    #[arg(long)]
    die_after: Option<u64>,
    /// Fault: stop answering after K requests
    #[arg(long)]
    hang_after: Option<u64>,
    /// Fault: print a line that is not JSON after K requests
    #[arg(long)]
    garbage_after: Option<u64>,
    /// Fault: print JSON that is not a protocol message after K requests
    #[arg(long)]
    off_protocol_after: Option<u64>,
    /// Fault: answer the wrong id after K requests
    #[arg(long)]
    wrong_id_after: Option<u64>,
    /// Fault: report a negative distance after K requests
    #[arg(long)]
    negative_after: Option<u64>,
    /// The protocol version to answer with (1 leaves out every field version 2 added)
    #[arg(long, default_value_t = PROTOCOL_VERSION)]
    protocol: u32,
    /// The capabilities to announce (default: contact,release)
    #[arg(long, default_value = "contact,release")]
    capabilities: String,
    /// The probe radius to announce at the handshake (default: --radius)
    #[arg(long)]
    announce_radius: Option<f64>,
    /// The press to announce at the handshake (default: --press)
    #[arg(long)]
    announce_press: Option<f64>,
    /// A release offset to announce at the handshake (default: none stated)
    #[arg(long, allow_negative_numbers = true)]
    announce_release_offset: Option<f64>,
    /// A contact offset to announce at the handshake (default: none stated)
    #[arg(long, allow_negative_numbers = true)]
    announce_contact_offset: Option<f64>,
    /// Where the probe is, announced at the handshake, e.g. `0,0,1.3`
    #[arg(long)]
    at: Option<String>,
    /// Answer `infeasible` to these requests (ids, e.g. `1,2`; `all` for every `execute`)
    #[arg(long)]
    infeasible: Option<String>,
    /// Answer `infeasible` to the goal motion
    #[arg(long)]
    infeasible_goal: bool,
    /// Report the goal reached this far above the target (m): a ball resting on a surface
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    reached_offset: f64,
    /// Fault: give a normal that is not a unit vector after K requests
    #[arg(long)]
    bad_normal_after: Option<u64>,
    /// Fault: report a negative force after K requests
    #[arg(long)]
    negative_force_after: Option<u64>,
    /// Report this contact force (N) with every touch that fired
    #[arg(long)]
    force: Option<f64>,
    /// Announce this force limit (N) at the handshake
    #[arg(long, allow_negative_numbers = true)]
    force_limit: Option<f64>,
    /// With `--infeasible`: say the probe moved here before refusing, e.g. `0.3,0,1.1`
    #[arg(long)]
    infeasible_at: Option<String>,
    /// Fault: report `fired: false` with a distance after K requests
    #[arg(long)]
    unfired_distance_after: Option<u64>,
    /// Fault: report an `outcome` that contradicts `fired` after K requests
    #[arg(long)]
    wrong_outcome_after: Option<u64>,
    /// Fault: report a contact point outside the workspace after K requests
    #[arg(long)]
    far_contact_after: Option<u64>,
}

/// Three comma-separated numbers.
fn point(text: &str, flag: &str) -> Result<[f64; 3], String> {
    let v: Vec<f64> = text
        .split(',')
        .map(|s| s.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|e| format!("{flag}: {e}"))?;
    match v.as_slice() {
        [x, y, z] => Ok([*x, *y, *z]),
        _ => Err(format!("{flag} needs x,y,z")),
    }
}

fn world(args: &Args) -> Result<World, String> {
    let v: Vec<f64> = args
        .table
        .split(',')
        .map(|s| s.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|e| format!("--table: {e}"))?;
    if v.len() < 5 {
        return Err("--table needs x,y,z,w,l[,yaw_deg]".into());
    }
    let yaw = v.get(5).copied().unwrap_or(0.0).to_radians();
    let half = [v[3] / 2.0, v[4] / 2.0, args.thickness / 2.0];
    let table = Solid::cuboid([v[0], v[1], v[2] - args.thickness / 2.0], half, [0.0, 0.0, yaw]);
    let (r, d) = (args.radius, args.press);
    if !(0.0..r).contains(&d) {
        return Err(format!("--press {d}: must be in [0, the radius {r})"));
    }
    if args.contact_offset.is_nan() || args.contact_offset.abs() > 0.1 {
        return Err(format!(
            "--contact-offset {}: must be within 10 cm",
            args.contact_offset
        ));
    }
    Ok(World {
        solids: vec![table],
        floor: Some(0.0),
        shift: Shift {
            reach: (r * r - (r - d) * (r - d)).sqrt(),
            release: 0.0,
            contact: args.contact_offset,
            depth: r - d,
        },
    })
}

fn main() {
    let args = Args::parse();
    let world = match world(&args) {
        Ok(w) => w,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    let at = match args.at.as_deref().map(|t| point(t, "--at")).transpose() {
        Ok(at) => at,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    let infeasible_at = match args
        .infeasible_at
        .as_deref()
        .map(|t| point(t, "--infeasible-at"))
        .transpose()
    {
        Ok(at) => at,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    let infeasible = |id: u64| {
        args.infeasible.as_deref().is_some_and(|list| {
            list == "all" || list.split(',').any(|k| k.trim().parse::<u64>().is_ok_and(|k| k == id))
        })
    };
    let v2 = args.protocol >= 2;
    let stdin = std::io::stdin();
    let mut out = std::io::stdout();
    let mut served = 0u64;
    let say = |reply: &Reply, out: &mut std::io::Stdout| {
        let _ = writeln!(out, "{}", serde_json::to_string(reply).unwrap_or_default());
        let _ = out.flush();
    };
    for line in stdin.lock().lines().map_while(Result::ok) {
        let request: Request = match serde_json::from_str(&line) {
            Ok(r) => r,
            Err(e) => {
                say(
                    &Reply::Error {
                        id: None,
                        message: format!("not a request: {e}"),
                    },
                    &mut out,
                );
                continue;
            }
        };
        if matches!(request, Request::Execute { .. } | Request::Goal { .. }) {
            served += 1;
            if args.die_after.is_some_and(|k| served > k) {
                eprintln!("dying as asked, at request {served}");
                std::process::exit(3);
            }
            if args.hang_after.is_some_and(|k| served > k) {
                eprintln!("hanging as asked, at request {served}");
                std::thread::sleep(std::time::Duration::from_secs(3600));
            }
            if args.garbage_after.is_some_and(|k| served > k) {
                let _ = writeln!(out, "Traceback (most recent call last): oops");
                let _ = out.flush();
                continue;
            }
            if args.off_protocol_after.is_some_and(|k| served > k) {
                let _ = writeln!(out, "{{\"type\": \"weather\", \"sunny\": true}}");
                let _ = out.flush();
                continue;
            }
            if args.delay_ms > 0 {
                std::thread::sleep(std::time::Duration::from_millis(args.delay_ms));
            }
        }
        match request {
            Request::Hello { .. } => say(
                &Reply::Hello {
                    protocol: args.protocol,
                    bridge: "seqasub-table-bridge".into(),
                    capabilities: args.capabilities.split(',').map(|c| c.trim().to_string()).collect(),
                    probe: v2.then_some(ProbeInfo {
                        radius: args.announce_radius.unwrap_or(args.radius),
                        press: Some(args.announce_press.unwrap_or(args.press)),
                        release_offset: args.announce_release_offset,
                        contact_offset: args.announce_contact_offset,
                    }),
                    at: if v2 { at } else { None },
                    force_limit: args.force_limit.filter(|_| v2),
                },
                &mut out,
            ),
            Request::Execute { id, .. } if v2 && infeasible(id) => say(
                &Reply::Infeasible {
                    id,
                    reason: format!("request {id} is outside this robot's reach (as asked by --infeasible)"),
                    at: infeasible_at,
                },
                &mut out,
            ),
            Request::Execute { id, step, motion, .. } => {
                let motion = seqasub::Motion::from(motion);
                let truth = world.observe(args.radius, &motion.segment());
                let mut rng = ChaCha8Rng::seed_from_u64(seqasub::seed::derive_seed(args.seed, step as u64));
                let noise = Normal::new(0.0, args.noise).map(|n| n.sample(&mut rng)).unwrap_or(0.0);
                // A biased or late guard cannot take the ball into the table: a touch stops where
                // it touched (a late release is real travel past the edge).
                let segment = motion.segment();
                let travelled = match (truth, world.geometry(args.radius, &segment)) {
                    (Some(e), Some(g)) if segment.guard != seqasub::tree::Guard::Release || e.blocked => {
                        e.distance.min(g.distance)
                    }
                    (Some(e), _) => e.distance,
                    (None, _) => motion.max_length,
                };
                let end = motion.point_at(travelled);
                let mut distance = truth.map(|e| (e.distance + noise).clamp(0.0, motion.max_length));
                if args.negative_after.is_some_and(|k| served > k) {
                    distance = Some(-0.1);
                }
                let after = |k: Option<u64>| k.is_some_and(|k| served > k);
                let fired = truth.is_some() || distance.is_some();
                let blocked = truth.is_some_and(|e| e.blocked);
                let mut outcome = match (fired, motion.guard, blocked) {
                    (false, _, _) => Outcome::None,
                    (true, seqasub::tree::Guard::Contact, _) => Outcome::Contact,
                    (true, seqasub::tree::Guard::Release, false) => Outcome::Released,
                    (true, seqasub::tree::Guard::Release, true) => Outcome::Blocked,
                };
                if after(args.wrong_outcome_after) {
                    outcome = if fired { Outcome::None } else { Outcome::Contact };
                }
                let force = args.force.filter(|_| fired);
                let (mut fired, mut force, mut normal, mut contact_point) = (fired, force, None, None);
                if after(args.unfired_distance_after) {
                    fired = false;
                    distance = Some(0.1);
                }
                if after(args.negative_force_after) {
                    force = Some(-1.0);
                }
                if after(args.bad_normal_after) {
                    normal = Some([0.0, 0.0, 2.0]);
                }
                if after(args.far_contact_after) {
                    contact_point = Some([0.0, 0.0, 1e9]);
                }
                let id = if args.wrong_id_after.is_some_and(|k| served > k) {
                    id + 100
                } else {
                    id
                };
                say(
                    &Reply::Observation {
                        id,
                        fired,
                        distance,
                        end,
                        contact_point,
                        force,
                        blocked,
                        outcome: v2.then_some(outcome),
                        normal,
                    },
                    &mut out,
                );
            }
            Request::Goal { id, .. } if v2 && args.infeasible_goal => say(
                &Reply::Infeasible {
                    id,
                    reason: "the goal is outside this robot's reach (as asked by --infeasible-goal)".into(),
                    at: None,
                },
                &mut out,
            ),
            Request::Goal { id, target } => say(
                &Reply::Reached {
                    id,
                    reached: [target[0], target[1], target[2] + args.reached_offset],
                },
                &mut out,
            ),
            Request::Shutdown => return,
        }
    }
}
