"""What the study table scripts share: writing a list of rows as a CSV file."""
import csv


def write_rows(path, rows):
    """Writes `rows` (dicts with the same keys, at least one) to `path`, a header line first."""
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
