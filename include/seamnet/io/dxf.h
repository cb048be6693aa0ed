#pragma once
/// DXF-AAMA and ASTM D6673 pattern files, the exchange format of pattern CAD systems (Gerber
/// AccuMark, Lectra, Optitex, CLO …), read into a seamnet::Pattern with no stitches.
///
/// What the reader understands (ASCII DXF R12/R13 subset these files use):
///  - One BLOCK per piece and size, placed by an INSERT in ENTITIES (scale and rotation are applied;
///    blocks that no INSERT names are ignored when the file has INSERTs at all).
///  - Layers: 1 boundary (cut line), 14 sew line (preferred as the panel boundary: seams are sewn on
///    it; without it a warning says the seam allowance is included), 2 turn points (recorded as
///    boundary vertex indices in `Panel::extra["dxf_turn_points"]`), 3 curve points (not needed: the
///    boundary polyline passes through them), 4 and 80–83 notches, 6 mirror line, 7 grain line,
///    8 internal lines, 11 internal cut-outs (kept with the internal lines), 13 drill holes.
///    ASTM's layers 84/85 (the boundary and internal lines again, resampled within the curve
///    tolerance) are ignored, so the AAMA and ASTM exports of a style give the same panels.
///  - Entities: POLYLINE/VERTEX/SEQEND, LWPOLYLINE (bulges become circular arcs), LINE, ARC, CIRCLE,
///    POINT, TEXT, INSERT. Exporters write the boundary as one open polyline per stretch between
///    turn points; the pieces are chained into one closed loop, one line (or arc) edge per segment.
///  - Piece text `Piece Name:`, `Size:`, `Quantity:`; style text `Sample Size:`, `Units:`
///    (ENGLISH = inches, METRIC = millimetres, as the standard says and the piece sizes confirm;
///    the `$INSUNITS` header variable is the fall-back).
///  - Grading: a graded file holds every piece once per size. The sample size is taken unless
///    `DxfReadOptions::size` names another; pieces without a `Size:` belong to every size. The
///    quantity of a piece is read from whichever of its size blocks carries it (usually the sample).
///  - Quantity: AAMA `Quantity: n` gives ceil(n/2) pieces as drawn and floor(n/2) mirrored ones
///    (a pair for n = 2, the usual left/right); ASTM `Quantity: a,b` gives a as drawn, b mirrored.
///    Names: `<piece>`, `<piece>_mirror`, then `<piece>_2`, `<piece>_mirror_2` … A mirrored copy is
///    reflected about the axis through its bounding-box centre that runs along its grain line
///    (vertical, or horizontal when the grain line lies closer to x; vertical without one), so it
///    keeps its grain and its top where they were; the vertex order is kept (so it runs the other
///    way round, as GarmentCode's mirrored panels do). Quantity 0 (seen in
///    real exports) is read as 1, with a warning.
///  - Mirror line (layer 6): the block holds half of a piece cut on the fold. The half is unfolded
///    about the line into the whole piece (`DxfReadOptions::unfold_mirror_lines`); marks off the
///    fold are mirrored with it.
/// Geometry comes out in cm, Y up (DXF is already Y up); panel translation and rotation are zero.
///
/// Failure modes, each a ParseError naming the file and the block or line: binary or garbage input,
/// truncation (a section or block without its end marker, a group code without a value), numbers
/// that are not finite or are beyond ±1e8, a piece without a boundary, a boundary with fewer than
/// 3 points or zero area or an open gap, unknown or missing units, an unknown size, no pieces.

#include <string>

#include "seamnet/pattern/pattern.h"

namespace seamnet {

struct DxfReadOptions {
  /// Graded size to import (matched without regard to case); empty: the file's sample size.
  std::string size;
  /// Overrides the file's units: "mm", "cm" or "in"; empty: from `Units:` (or `$INSUNITS`).
  std::string units;
  /// Use the sew line (layer 14) as the boundary where a piece has one.
  bool use_sew_line = true;
  /// Unfold half pieces about their mirror line (layer 6) into the whole piece.
  bool unfold_mirror_lines = true;
  /// Expand `Quantity:` into copies (mirrored ones for left/right pairs); false: one panel a piece.
  bool expand_quantity = true;
  /// Reject self-intersecting boundaries instead of warning.
  bool strict = false;
};

/// Reads a DXF-AAMA / ASTM D6673 file. Throws ParseError naming the file and the block or line.
Pattern read_dxf(const std::string& path, const DxfReadOptions& options = {});
/// The same from text; `source` names it in messages.
Pattern parse_dxf(const std::string& text, const std::string& source, const DxfReadOptions& options = {});

}  // namespace seamnet
