#!/usr/bin/python3
"""Generate src/io/cie_tables.cpp: CIE 1931 2-degree colour matching functions and the D65 spectrum,
380-780 nm every 5 nm (81 samples), from the Debian package colord-data.

Usage (from the repository root):  /usr/bin/python3 tools/make_colour_tables.py
Options: --cmf FILE --illuminant FILE --output FILE (defaults: the colord-data files, src/io/cie_tables.cpp).

The colord files are CGATS/IT8 text: a BEGIN_DATA_FORMAT block naming the columns SPEC_<nm>, then a
BEGIN_DATA block with one row per set (x-bar, y-bar, z-bar for the CMF file; one row for D65). Both
files already hold 5 nm samples (CMF 360-830 nm, D65 300-830 nm), so "resampling" is picking the
columns SPEC_380 ... SPEC_780; no interpolation is done. The values are copied digit for digit.
"""
import argparse
import os
import subprocess
import sys

DEFAULT_CMF = "/usr/share/colord/cmf/CIE1931-2deg-XYZ.cmf"
DEFAULT_ILLUMINANT = "/usr/share/colord/illuminant/CIE-D65.sp"
START_NM, END_NM, STEP_NM = 380, 780, 5
WAVELENGTHS = list(range(START_NM, END_NM + 1, STEP_NM))  # 81 samples


def read_cgats_spectra(path):
    """Return (wavelengths in nm, list of rows of value strings) from a colord CGATS spectral file."""
    with open(path, encoding="ascii") as f:
        lines = [line.strip() for line in f]
    try:
        fmt_begin = lines.index("BEGIN_DATA_FORMAT")
        fmt_end = lines.index("END_DATA_FORMAT")
        data_begin = lines.index("BEGIN_DATA")
        data_end = lines.index("END_DATA")
    except ValueError:
        sys.exit(f"{path}: not a CGATS spectral file (missing BEGIN_DATA_FORMAT/BEGIN_DATA)")
    columns = " ".join(lines[fmt_begin + 1:fmt_end]).split()
    wavelengths = []
    for name in columns:
        if not name.startswith("SPEC_"):
            sys.exit(f"{path}: unexpected column '{name}' (expected SPEC_<nm>)")
        wavelengths.append(float(name[5:]))
    rows = [line.split() for line in lines[data_begin + 1:data_end] if line]
    for row in rows:
        if len(row) != len(columns):
            sys.exit(f"{path}: a data row has {len(row)} values for {len(columns)} columns")
        for value in row:
            float(value)  # must parse; the C++ compiler will read the same digits
    return wavelengths, rows


def pick(path, wavelengths, row):
    """The value strings of `row` at WAVELENGTHS (exact 5 nm samples must be present)."""
    picked = []
    for nm in WAVELENGTHS:
        if float(nm) not in wavelengths:
            sys.exit(f"{path}: no sample at {nm} nm; this script expects 5 nm samples over 380-780 nm")
        picked.append(row[wavelengths.index(float(nm))])
    return picked


def package_version():
    try:
        out = subprocess.run(["dpkg-query", "-W", "colord-data"], capture_output=True, text=True, check=True)
        return out.stdout.strip().replace("\t", " ")
    except (OSError, subprocess.CalledProcessError):
        return "colord-data (version unknown: dpkg-query failed)"


def format_array(name, values, comment):
    lines = [f"// {comment}", f"const std::array<double, kSampleCount> {name} = {{"]
    for i in range(0, len(values), 6):
        chunk = values[i:i + 6]
        lines.append("    " + ", ".join(chunk) + ",")
    lines.append("};")
    return "\n".join(lines)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cmf", default=DEFAULT_CMF)
    parser.add_argument("--illuminant", default=DEFAULT_ILLUMINANT)
    parser.add_argument("--output", default=os.path.join(here, "..", "src", "io", "cie_tables.cpp"))
    args = parser.parse_args()

    cmf_nm, cmf_rows = read_cgats_spectra(args.cmf)
    if len(cmf_rows) != 3:
        sys.exit(f"{args.cmf}: expected 3 rows (x-bar, y-bar, z-bar), found {len(cmf_rows)}")
    d65_nm, d65_rows = read_cgats_spectra(args.illuminant)
    if len(d65_rows) != 1:
        sys.exit(f"{args.illuminant}: expected 1 row, found {len(d65_rows)}")
    x_bar, y_bar, z_bar = (pick(args.cmf, cmf_nm, row) for row in cmf_rows)
    d65 = pick(args.illuminant, d65_nm, d65_rows[0])

    text = f"""// GENERATED FILE, do not edit. Regenerate with:  /usr/bin/python3 tools/make_colour_tables.py
//
// CIE 1931 2-degree colour matching functions and CIE standard illuminant D65, {START_NM}-{END_NM} nm
// every {STEP_NM} nm ({len(WAVELENGTHS)} samples), copied digit for digit from the 5 nm samples of
//   {args.cmf}
//   {args.illuminant}
// Debian package: {package_version()}
// D65 is relative spectral power as stored there (1.0 at 560 nm); only ratios matter.
#include "io/cie_tables.hpp"

namespace tfsph::cie {{

{format_array("kXBar", x_bar, "x-bar(lambda)")}

{format_array("kYBar", y_bar, "y-bar(lambda)")}

{format_array("kZBar", z_bar, "z-bar(lambda)")}

{format_array("kD65", d65, "D65 relative spectral power")}

}}  // namespace tfsph::cie
"""
    with open(args.output, "w", encoding="ascii") as f:
        f.write(text)
    print(f"wrote {os.path.normpath(args.output)} ({len(WAVELENGTHS)} samples)")


if __name__ == "__main__":
    main()
