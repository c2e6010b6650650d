#!/usr/bin/env python3
"""table.py CSV...: the rows of run.sh's results as one markdown table (the README's)."""
import csv
import sys


def main():
    print("| problem | n | program | variant | ranks | increments | CPU s | wall s | value | rel. error | status |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for path in sys.argv[1:]:
        with open(path) as f:
            rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
        for r in rows:
            print(f"| {r['problem']} | {r['n']} | {r['program']} | {r['variant']} | {r['ranks']} | "
                  f"{r['increments']} | {r['cpu_s']} | {r['wall_s']} | {r['value'] or '—'} | "
                  f"{r['rel_error'] or '—'} | {r['status']} |")


if __name__ == "__main__":
    main()
