//! Mutants of the shipped hierarchies and the test files, for the mutation test and the language
//! server's fuzz: tokens deleted, duplicated, swapped, or inserted from a list of troublemakers.
//! Mutant `k` is a function of `k` alone (`seqasub::seed::derive_seed`).

/// What the insertions draw from: punctuation, keywords, extreme numbers, multi-byte text
/// (accented, four-byte, a bidirectional override) and the pieces of `let` chains (with the
/// `let_doubling` and `let_uses` files in the corpus, mutants that double a `let` again or use it
/// once more).
pub const INSERTS: [&str; 38] = [
    "{",
    "}",
    "(",
    ")",
    "[",
    "]",
    ",",
    "-",
    "0",
    "1e999",
    "deg",
    "root",
    "task",
    "children",
    "at",
    ".contact",
    "x",
    "/",
    "\u{e9}",
    "\n",
    "0 / 0",
    "1e300 m",
    "// caf\u{e9}\n",
    "\u{1f980}",
    "\u{202e}",
    "\"caf\u{e9}\"",
    "\nlet ",
    " = ",
    " + ",
    "a10",
    "z",
    "/// doc\n",
    "//",
    "- -",
    ".",
    "1.",
    "e5",
    "\t",
];

/// Draws of mutant `k`: the `i`-th is `derive_seed(k, i)`, so a mutant is a function of `k` alone.
pub struct Draws {
    mutant: u64,
    drawn: u64,
}

impl Draws {
    /// The draws of mutant (or fuzz step) `k`.
    pub fn new(k: u64) -> Draws {
        Draws { mutant: k, drawn: 0 }
    }

    pub fn below(&mut self, n: usize) -> usize {
        self.drawn += 1;
        (seqasub::seed::derive_seed(self.mutant, self.drawn) % n.max(1) as u64) as usize
    }
}

pub fn corpus() -> Vec<String> {
    ["hierarchies", "tests/data/ok", "tests/data/err", "tests/data/trust"]
        .iter()
        .flat_map(|dir| super::hier_files(dir))
        .filter(|p| std::fs::metadata(p).is_ok_and(|m| m.len() < 20_000))
        .map(|p| std::fs::read_to_string(p).expect("read"))
        .collect()
}

pub fn mutant(files: &[String], k: u64) -> String {
    let mut rng = Draws::new(k);
    let mut toks = super::tokens(&files[rng.below(files.len())]);
    for _ in 0..1 + rng.below(4) {
        let n = toks.len();
        if n == 0 {
            toks.push(INSERTS[rng.below(INSERTS.len())].to_string());
            continue;
        }
        match rng.below(4) {
            0 => {
                toks.remove(rng.below(n));
            }
            1 => {
                let i = rng.below(n);
                let t = toks[i].clone();
                toks.insert(i, t);
            }
            2 => {
                let (a, b) = (rng.below(n), rng.below(n));
                toks.swap(a, b);
            }
            _ => {
                let i = rng.below(n + 1);
                toks.insert(i, INSERTS[rng.below(INSERTS.len())].to_string());
            }
        }
    }
    toks.concat()
}
