"""The worked examples of docs/python.md run, and say what the page says they say."""
import os
import re
import subprocess
import sys

EXAMPLES = os.path.join(os.environ["FIRETRACK_SOURCE_DIR"], "examples", "python")


def run(name):
    done = subprocess.run([sys.executable, os.path.join(EXAMPLES, name)], check=True, capture_output=True, text=True)
    return done.stdout


def test_the_morris_example_computes_firetracks_mu_star_by_hand():
    out = run("morris_numpy.py")
    difference = float(re.search(r"largest difference between the two mu\*: (\S+);", out).group(1))
    assert difference < 1e-12
    assert out.count("gains.") == 10


def test_the_episode_example_flies_both_policies_to_the_end():
    out = run("episode.py")
    returns = [float(x) for x in re.findall(r"return\s+([0-9.]+)", out)]
    assert len(returns) == 2
    # The reward is FC(k) minus the energy share spent: each step's is below 1, and a fleet
    # that covers something earns more than nothing over 3000 steps.
    assert all(0.0 < r < 3000.0 for r in returns)
