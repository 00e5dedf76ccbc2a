#!/usr/bin/env python3
"""Writes assets/fonts/Ubuntu-Light-subset.ttf: the UI's text font cut to
the scripts the app writes (docs/ci.md §Web build size).

Source: Ubuntu-Light.ttf of the crate epaint_default_fonts 0.37.0 (the font
egui embeds by default; Ubuntu Font Licence 1.0, UFL.txt here). Tool:
fontTools 4.55.3 (`pip install fonttools==4.55.3`). Same input, same bytes.

Usage: python3 assets/fonts/subset.py PATH/TO/Ubuntu-Light.ttf
"""
import sys
from pathlib import Path

from fontTools import subset

# Latin (basic, Latin-1), Greek, punctuation, super- and subscripts,
# currency, letterlike symbols, number forms, arrows, mathematical
# operators, geometric shapes, and the replacement character. Latin
# Extended-A (Polish, Czech, Turkish…) is left out to keep the web build
# within its budget: a lesson in such a language brings it back.
RANGES = [
    (0x0020, 0x007E), (0x00A0, 0x00FF), (0x0370, 0x03FF),
    (0x2000, 0x206F), (0x2070, 0x209F), (0x20A0, 0x20CF),
    (0x2100, 0x214F), (0x2150, 0x218F), (0x2190, 0x21FF),
    (0x2200, 0x22FF), (0x25A0, 0x25FF), (0xFFFD, 0xFFFD),
]


def main() -> None:
    src = Path(sys.argv[1])
    out = Path(__file__).with_name("Ubuntu-Light-subset.ttf")
    options = subset.Options()
    # Keep the layout (kerning) and hinting, so text renders as before;
    # drop only glyphs outside RANGES and two tables egui never reads. No
    # timestamps: the same bytes.
    options.layout_features = ["*"]
    options.name_IDs = ["*"]
    options.notdef_outline = True
    options.recalc_timestamp = False
    # Device metrics for GDI's hinted widths, which egui's rasteriser
    # (skrifa, with its own hinting from fpgm/prep/glyf) never reads.
    options.drop_tables += ["hdmx", "VDMX"]
    font = subset.load_font(str(src), options)
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=[c for lo, hi in RANGES for c in range(lo, hi + 1)])
    subsetter.subset(font)
    subset.save_font(font, str(out), options)
    print(f"{src.stat().st_size} → {out.stat().st_size} bytes: {out}")


if __name__ == "__main__":
    main()
