//! Using seqasub as a library: compile a hierarchy, run it against the simulator with a known
//! truth, and read the report and the events.
//!
//! ```sh
//! cargo run --release --example run_from_rust -- hierarchies/hand_table.hier
//! ```

use seqasub::log::{Event, Recorder};
use seqasub::seed::{STREAM_NOISE, derive_seed};
use seqasub::{Interpreter, RunConfig, RunMetadata, Simulator};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "hierarchies/hand_table.hier".into());
    let source = std::fs::read_to_string(&path)?;
    // A file with mistakes returns every diagnostic, `file:line:column: error[code]: message`.
    let tree = seqasub::compile(&source).map_err(|e| e.with_name(&path))?;
    // The true world: every parameter at its prior mean, nudged by a centimetre.
    let truth: Vec<f64> = tree.params.iter().map(|p| p.mean + 0.01).collect();
    let seed = 7;
    let mut backend = Simulator::new(&tree, &truth, derive_seed(seed, STREAM_NOISE));
    let mut events = Recorder::default();
    let config = RunConfig::for_tree(&tree).with_seed(seed).with_truth(truth);
    let metadata = RunMetadata::new(&path, &source);
    let report = Interpreter::new(&tree, &mut backend, vec![&mut events], config, metadata)?.run()?;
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
