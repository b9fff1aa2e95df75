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
use seqasub::backend::protocol::{PROTOCOL_VERSION, Reply, Request};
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
    /// The protocol version to announce
    #[arg(long, default_value_t = PROTOCOL_VERSION)]
    protocol: u32,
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
            release: (r * r - (r - d) * (r - d)).sqrt(),
            contact: args.contact_offset,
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
                    capabilities: vec!["contact".into(), "release".into()],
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
                let id = if args.wrong_id_after.is_some_and(|k| served > k) {
                    id + 100
                } else {
                    id
                };
                say(
                    &Reply::Observation {
                        id,
                        fired: truth.is_some() || distance.is_some(),
                        distance,
                        end,
                        contact_point: None,
                        force: None,
                        blocked: truth.is_some_and(|e| e.blocked),
                    },
                    &mut out,
                );
            }
            Request::Goal { id, target } => say(&Reply::Reached { id, reached: target }, &mut out),
            Request::Shutdown => return,
        }
    }
}
