#!/usr/bin/env python3
"""scripts/campaign's sweeps on this machine (issue 31, DDS domains 180-181: --domain-base 180,
one job): the grid, one column per swept key, every value in its run's scenario, each run's
figures as its summary says, the aggregates, the ranking, the campaign file written and run
again to the same table, the progress line on a terminal and to a pipe, and every bad sweep
refused before anything runs, naming the file and key."""
import math
import os
import pty
import re
import shutil
import subprocess
import tempfile
import threading
import unittest

import yaml

from campaign_support import (ATTEMPTS, BIN, CAMPAIGN, PAPER, WALL, campaign, processes_under,
                              read_table, retried, summary, without_wall)

DOMAINS = ["--jobs", "1", "--domain-base", "180"]
SWEEPS = ["--sweep", "controller.yaml:law=asm,smc",
          "--sweep", "controller.yaml:presets.tuned.lambda[0]=1.5,3"]


def run_on_a_terminal(args):
    """scripts/campaign with stderr on a pseudo-terminal: (exit code, stdout, what the terminal
    got)."""
    master, slave = pty.openpty()
    got = []

    def read():
        while True:
            try:
                data = os.read(master, 4096)
            except OSError:
                return
            if not data:
                return
            got.append(data)
    reader = threading.Thread(target=read)
    reader.start()
    proc = subprocess.run([CAMPAIGN] + args, env=dict(os.environ, ROVSIM_BIN=BIN),
                          stdout=subprocess.PIPE, stderr=slave, text=True, timeout=240)
    os.close(slave)
    reader.join(10)
    os.close(master)
    return proc.returncode, proc.stdout, b"".join(got).decode(errors="replace")


class SweepTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="rovsim-campaign-sweep-")
        cls.out = os.path.join(cls.tmp, "sweep")
        cls.code, cls.stdout, cls.terminal = run_on_a_terminal(
            [PAPER, "--seeds", "2", "--first-seed", "3", "--duration", "12", "--out", cls.out,
             "--lock-dir", os.path.join(cls.tmp, "locks")] + SWEEPS + DOMAINS)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_the_grid_runs_with_one_column_per_swept_key(self):
        self.assertEqual(self.code, 0, self.stdout + self.terminal)
        header, rows = read_table(os.path.join(self.out, "campaign.csv"))
        self.assertEqual(header[:4], ["point", "controller.yaml:law",
                                      "controller.yaml:presets.tuned.lambda[0]", "seed"])
        self.assertEqual([(r["controller.yaml:law"], r["controller.yaml:presets.tuned.lambda[0]"],
                           r["seed"]) for r in rows],
                         [(law, lam, seed) for law in ("asm", "smc") for lam in ("1.5", "3")
                          for seed in ("3", "4")])
        for r in rows:
            self.assertEqual(r["error"], "")
            self.assertEqual(r["attempts"], "1")

    def test_each_run_has_its_values_in_its_scenario_and_its_summary_in_its_row(self):
        _, rows = read_table(os.path.join(self.out, "campaign.csv"))
        for r in rows:
            run = f"p{r['point']}-s{r['seed']}"
            scenario = os.path.join(self.out, "runs", run, "scenario")
            with open(os.path.join(scenario, "controller.yaml")) as f:
                controller = yaml.safe_load(f)
            with open(os.path.join(scenario, "disturbance.yaml")) as f:
                disturbance = yaml.safe_load(f)
            self.assertEqual(controller["law"], r["controller.yaml:law"])
            self.assertEqual(controller["presets"]["tuned"]["lambda"][0],
                             float(r["controller.yaml:presets.tuned.lambda[0]"]))
            self.assertEqual(controller["presets"]["tuned"]["lambda"][1:], [1.5, 1.5, 2.0, 2.0, 1.5])
            self.assertEqual(disturbance["model"]["seed"], int(r["seed"]))
            s = summary(self.out, run)
            self.assertEqual(float(r["max_rel_error_pct_x"]), s["max_rel_error_pct"]["x"])
            self.assertEqual(float(r["rms_error_m_z"]), s["rms_error_m"]["z"])
            self.assertEqual(float(r["peak_thrust_n"]), s["peak_thrust_n"])
            self.assertEqual(s["controller"], r["controller.yaml:law"])  # the monitor heard it

    def test_the_swept_values_and_the_seeds_change_the_runs(self):
        _, rows = read_table(os.path.join(self.out, "campaign.csv"))
        by = {(r["point"], r["seed"]): float(r["rms_error_m_x"]) for r in rows}
        self.assertNotEqual(by[("0", "3")], by[("2", "3")])  # asm against smc
        self.assertNotEqual(by[("0", "3")], by[("1", "3")])  # lambda_x 1.5 against 3
        self.assertNotEqual(by[("0", "3")], by[("0", "4")])  # seed 3 against 4

    def test_the_aggregates_are_each_points_mean_worst_and_spread(self):
        _, rows = read_table(os.path.join(self.out, "campaign.csv"))
        _, aggregates = read_table(os.path.join(self.out, "aggregate.csv"))
        checked = 0
        for a in aggregates:
            if a["figure"] not in ("max_rel_error_pct_x", "peak_thrust_n", "chattering_n_per_s"):
                continue
            values = [float(r[a["figure"]]) for r in rows if r["point"] == a["point"]]
            self.assertEqual(len(values), 2)
            self.assertAlmostEqual(float(a["mean"]), sum(values) / 2, places=12)
            self.assertEqual(float(a["worst"]), max(values))
            self.assertAlmostEqual(float(a["spread"]), max(values) - min(values), places=12)
            checked += 1
        self.assertEqual(checked, 12)

    def test_the_points_are_ranked_best_first(self):
        _, aggregates = read_table(os.path.join(self.out, "aggregate.csv"))
        means = {a["point"]: float(a["mean"]) for a in aggregates
                 if a["figure"] == "max_rel_error_pct_x"}
        ranked = re.findall(r"^\s+(\d)\s+p(\d)\s", self.stdout, re.MULTILINE)
        self.assertEqual([p for _, p in ranked], sorted(means, key=means.get), self.stdout)
        with open(os.path.join(self.out, "report.html")) as f:
            page = f.read()
        order = re.findall(r"<tr(?: class=best)?><td>\d+</td><td>p(\d)</td>", page)
        self.assertEqual(order, sorted(means, key=means.get))

    def test_the_report_and_its_figures_are_beside_it(self):
        with open(os.path.join(self.out, "report.html")) as f:
            page = f.read()
        images = re.findall(r'<img src="([^"]+)"', page)
        self.assertEqual(images, ["fig-sweep-1.png", "fig-sweep-2.png", "fig-worst.png"])
        for image in images:
            with open(os.path.join(self.out, image), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", image)
        self.assertNotRegex(page, r"(src|href)=\"(https?:)?//", "the page needs the network")

    def test_the_progress_line_updates_in_place_on_a_terminal(self):
        self.assertIn("\r\x1b[Kcampaign: 0/8 runs, 0 failed", self.terminal)
        self.assertRegex(self.terminal, r"\r\x1b\[Kcampaign: 4/8 runs, 0 failed, \d+ s elapsed, "
                                        r"about \d+ s left")
        self.assertIn("\r\x1b[Kcampaign: 8/8 runs, 0 failed", self.terminal)

    def test_the_campaign_file_it_wrote_runs_the_same_table_again(self):
        again = os.path.join(self.tmp, "again")
        run = campaign(os.path.join(self.out, "campaign.yaml"), "--out", again, "--lock-dir",
                       os.path.join(self.tmp, "locks"), *DOMAINS)
        self.assertEqual(run.returncode, 0, run.stdout + run.stderr)
        print(retried(again), flush=True)  # a crashed run tried again: the machine's, as wall time
        self.assertEqual(without_wall(os.path.join(again, "campaign.csv"), (WALL, ATTEMPTS)),
                         without_wall(os.path.join(self.out, "campaign.csv"), (WALL, ATTEMPTS)))
        # Piped, the progress line is plain lines: no carriage return.
        self.assertNotIn("\r", run.stderr)
        self.assertIn("campaign: 8/8 runs, 0 failed", run.stderr)


class RefusedTest(unittest.TestCase):
    def refused(self, *sweep, words):
        with tempfile.TemporaryDirectory(prefix="rovsim-campaign-refused-") as tmp:
            out = os.path.join(tmp, "out")
            run = campaign(PAPER, "--seeds", "2", "--duration", "3", "--out", out, *sweep,
                           *DOMAINS, "--lock-dir", os.path.join(tmp, "locks"))
            self.assertEqual(run.returncode, 2, run.stdout + run.stderr)
            for w in words:
                self.assertIn(w, run.stderr)
            self.assertFalse(os.path.exists(os.path.join(out, "runs")), "runs were written")
            self.assertFalse(os.path.exists(os.path.join(out, "campaign.csv")))
            self.assertEqual(processes_under(tmp), [])
            return run.stderr

    def test_a_value_the_loader_refuses(self):
        self.refused("--sweep", "controller.yaml:presets.tuned.gamma0=0.5,2",
                     words=["presets.tuned.gamma0=2", "controller.yaml: key 'presets.tuned.gamma0'"])

    def test_a_choice_that_is_not_one(self):
        self.refused("--sweep", "controller.yaml:law=asm,pid",
                     words=["controller.yaml: key 'law'", "pid"])

    def test_a_misspelt_key(self):
        self.refused("--sweep", "controller.yaml:presets.tuned.lamda=[1, 1, 1, 1, 1, 1]",
                     words=["controller.yaml", "presets.tuned.lamda"])

    def test_a_key_that_no_loader_of_the_run_reads(self):
        self.refused("--sweep", "foxglove.yaml:port=9000,9001",
                     words=["foxglove.yaml: key 'port': no loader of the run reads it"])

    def test_a_file_the_scenario_does_not_have(self):
        self.refused("--sweep", "sensors.yaml:dvl.rate_hz=5",
                     words=["the scenario has no file sensors.yaml"])

    def test_a_list_element_beyond_the_list(self):
        self.refused("--sweep", "controller.yaml:presets.tuned.lambda[6]=1",
                     words=["controller.yaml", "a list of 6, so it has no element [6]"])

    def test_the_seed_key_and_a_bad_rank(self):
        self.refused("--sweep", "disturbance.yaml:model.seed=1,2", words=["--seeds"])
        self.refused("--rank", "max_error", words=["--rank max_error", "max_rel_error_pct_x"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
