# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""scripts/bench_python.py runs, and its agreement columns hold: BDE's k nearest are
scipy's cKDTree's, row for row, and its radius neighbourhoods have scipy's counts."""

import os
import re
import subprocess
import sys
import unittest

from support import DATA

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "bench_python.py")


class BenchPython(unittest.TestCase):
    def test_one_small_run_reports_every_case_and_agrees_with_the_peers(self):
        done = subprocess.run([sys.executable, SCRIPT, DATA, "--copies", "2", "--repeat", "1", "--threads", "2"],
                              capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)
        rows = {line.split()[0]: line for line in done.stdout.splitlines()[2:]}
        self.assertEqual(sorted(rows), ["knn", "normals", "radius", "read"])
        for line in rows.values():
            self.assertRegex(line, r"\d+\.\d\dx")
        self.assertIn("100.00% identical rows", rows["knn"])
        self.assertIn("100.00% equal counts", rows["radius"])
        within_one_degree = float(re.search(r"([\d.]+)% within 1 deg", rows["normals"]).group(1))
        self.assertGreaterEqual(within_one_degree, 99.9)


if __name__ == "__main__":
    unittest.main()
