//! Using seqasub as a library: compile a hierarchy, run it against the simulator with a known
//! truth, and read the report and the events.
//!
//! ```sh
//! cargo run --release --example run_from_rust -- hierarchies/hand_table.hier
//! ```

use seqasub::backend::sim::Simulator;
use seqasub::interp::{Interpreter, RunOptions, STREAM_NOISE, derive_seed};
use seqasub::log::{Event, Recorder};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "hierarchies/hand_table.hier".into());
    let source = std::fs::read_to_string(&path)?;
    let tree = match seqasub::compile(&source) {
        Ok(tree) => tree,
        Err(diagnostics) => {
            eprint!("{}", seqasub::diagnostics::render(&diagnostics, &path, &source, false));
            std::process::exit(1);
        }
    };
    // The true world: every parameter at its prior mean, nudged by a centimetre.
    let truth: Vec<f64> = tree.params.iter().map(|p| p.mean + 0.01).collect();
    let seed = 7;
    let mut backend = Simulator::new(&tree, &truth, derive_seed(seed, STREAM_NOISE));
    let mut events = Recorder::default();
    let options = RunOptions {
        seed,
        particles: tree.belief.particles,
        file: path.clone(),
        file_hash: seqasub::log::fingerprint(&source),
        source: source.clone(),
        truth: Some(truth),
        ..Default::default()
    };
    let report = Interpreter::new(&tree, &mut backend, vec![&mut events], options).run()?;
    for event in &events.0 {
        if let Event::Action {
            step,
            task,
            observation,
            belief,
            ..
        } = event
        {
            println!(
                "step {step} in {task}: fired {} at {:?}, ESS {:.0}",
                observation.fired, observation.distance, belief.ess
            );
        }
    }
    println!(
        "{} primitive actions, goal error {:.1} mm",
        report.primitive_actions,
        report.goal_error_m.unwrap_or(f64::NAN) * 1e3
    );
    for (name, estimate) in &report.posterior {
        println!("  {name} = {:.4} +- {:.4}", estimate.mean, estimate.std);
    }
    Ok(())
}
