"""The posterior standard deviation of every parameter against the step, over several seeds of
the built-in simulator, from the `action` events `on_event` receives. Plots with matplotlib when
it is installed (std_per_step.png), else prints the table.

    pip install ./python   # and, for the figure, matplotlib
    python examples/python/std_per_step.py
"""

import seqasub

tree = seqasub.load("hierarchies/peg_in_hole.hier")
names = [p["name"] for p in tree.parameters]
runs = []
for seed in range(1, 9):
    stds = []
    seqasub.run(tree, seed=seed, on_event=lambda e: stds.append(e["belief"]["std"]) if e["event"] == "action" else None)
    runs.append(stds)

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(names), figsize=(3 * len(names), 3), sharex=True)
    for k, (name, ax) in enumerate(zip(names, axes)):
        for stds in runs:
            ax.semilogy(range(1, len(stds) + 1), [s[k] * 1000 for s in stds], alpha=0.6)
        ax.set_title(name)
        ax.set_xlabel("step")
    axes[0].set_ylabel("posterior std (mm)")
    fig.tight_layout()
    fig.savefig("std_per_step.png", dpi=120)
    print("wrote std_per_step.png")
except ImportError:
    print("step " + " ".join(f"{n:>8}" for n in names) + "   (mm, seed 1; matplotlib not installed)")
    for step, s in enumerate(runs[0], start=1):
        print(f"{step:4} " + " ".join(f"{v * 1000:8.2f}" for v in s))
