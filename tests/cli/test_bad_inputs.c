/* test_bad_inputs.c: the catalogue of bad inputs of the leeward program (issue 8).
 * Each entry is a case file (or a command line) that must be refused, with the exit code
 * main.c documents and the words the one-line message must contain (file:line:column,
 * the key, the allowed range or values).  Every entry runs the real binary in a fresh
 * temporary folder and checks: the exit code; that stderr holds one message line with
 * all the expected words and no sanitizer report; that the output folder is absent or
 * empty afterwards (no partial outputs, no .NAME.tmp.PID left); that nothing else was
 * created beside the case file.  Then a valid run over an existing output folder shows
 * the outputs are replaced atomically: a failing run leaves the previous file intact.
 *
 * usage: test_bad_inputs LEEWARD_EXE SOURCE_ROOT
 *        test_bad_inputs --write-corpus tests/cli/corpus   (fuzzing seeds) */
#include "cli_run.h"

#include "harness.h"

/* Building blocks of the cases (kept small: eigenfunction method, one frequency). */
#define RECT                                                                              \
    "water: {depth: 1.0}\n"                                                               \
    "section: {shape: rectangle, breadth: 1.0, draft: 0.25}\n"                            \
    "method: eigenfunction\n"
#define FREQ "frequencies: {hz: [0.4]}\n"
#define MESH(file)                                                                        \
    "water: {depth: 2.35}\n"                                                              \
    "section: {shape: mesh, file: @SRC@/tests/meshio/bad/" file "}\n"                     \
    "frequencies: {hz: [0.5]}\n"
#define MOOR "water: {depth: 2.35}\nmooring:\n  lines:\n"
#define LINE_A "    - {name: a, fairlead: {x: -0.15, z: -0.1}, anchor: {x: -4.0, z: -2.35}, " \
               "length: 4.7, weight_in_water: 1.09}\n"
#define WAVES                                                                             \
    "water: {depth: 14.0}\n"                                                              \
    "regular: {periods_s: [8.0], directions_deg: [-90.0], height: 2.5}\n"
#define PROBE "probes:\n  - {name: mid, x: 0.0, y: 350.0}\n"
#define BREAKWATER "breakwater: {length: 800.0, distance_from_coast: 600.0, crest_height: 2.0, " \
                   "crest_width: 10.0, seaward_slope: \"1:1.5\"}\n"
#define COAST "coast: {type: beach, slope: \"1:40\"}\n"
#define RECT20 "water: {depth: 20.0}\nsection: {shape: rectangle, breadth: 1.0, draft: 0.25}\n" \
               "method: eigenfunction\n"

typedef struct bad_input {
    const char *name;
    const char *command; /* argv[1] */
    const char *yaml;    /* written to case.yaml; @SRC@ = source root; NULL: none */
    const char *args;    /* after the command, space separated; NULL = "@CASE@ -o @OUT@ -q";
                          * @CASE@, @OUT@, @FILE@ (a regular file) are replaced */
    int exit_code;       /* main.c: 2 usage, 3 invalid, 4 impossible, 5 file error */
    const char *expect[4]; /* all must be on the message line */
} bad_input;

static const bad_input catalogue[] = {
    /* ---- malformed YAML: libyaml's own mark */
    {"unclosed flow mapping", "hydro", "water: {depth: 1.0\nsection: {shape: rectangle}\n", NULL,
     3, {"case.yaml:2:8:", "malformed YAML", "flow mapping"}},
    {"tab indentation", "hydro", "water:\n\tdepth: 1.0\n", NULL, 3,
     {"case.yaml:2:1:", "malformed YAML"}},
    {"unterminated quote", "hydro", "water: {depth: \"1.0}\n", NULL, 3,
     {"case.yaml:", "malformed YAML", "quoted scalar"}},
    {"bad indentation", "hydro", "water:\n  depth: 1.0\n density: 1000\n", NULL, 3,
     {"case.yaml:3:2:", "malformed YAML", "block mapping"}},
    {"complex key", "hydro", "{water: {depth: 1.0}, ? [a]: 1}\n", NULL, 3,
     {"case.yaml:1:", "a key must be a plain name"}},
    {"undefined alias", "hydro", "water: {depth: 1.0}\nmethod: *undefined\n", NULL, 3,
     {"case.yaml:2:1:", "key 'method'", "alias", "undefined"}},
    {"second document", "hydro", "water: {depth: 1.0}\n---\nwater: {depth: 2.0}\n", NULL, 3,
     {"case.yaml:2:1:", "second YAML document"}},
    {"empty file", "hydro", "", NULL, 3, {"case.yaml", "empty"}},
    {"only a comment", "hydro", "# nothing here\n", NULL, 3, {"case.yaml", "empty"}},
    {"top level is a list", "hydro", "- water\n- section\n", NULL, 3,
     {"case.yaml:1:1:", "must be a mapping", "not a list"}},
    {"top level is a scalar", "hydro", "just some words\n", NULL, 3,
     {"case.yaml:1:1:", "must be a mapping", "single value"}},
    /* ---- unknown, missing, duplicate keys */
    {"unknown top-level key", "hydro", RECT FREQ "colour: red\n", NULL, 3,
     {"case.yaml:5:1:", "unknown key 'colour'"}},
    {"unknown nested key", "hydro", "water: {depth: 1.0, salinity: 35}\n", NULL, 3,
     {"case.yaml:1:21:", "unknown key 'water.salinity'", "allowed keys of water"}},
    {"unknown key in a list entry", "mooring",
     MOOR "    - {name: a, fairlead: {x: -0.15, z: -0.1, y: 0}, anchor: {x: -4.0, z: -2.35}, "
          "length: 4.7, weight_in_water: 1.09}\n",
     NULL, 3, {"case.yaml:4:47:", "unknown key 'mooring.lines[0].fairlead.y'"}},
    {"missing water.depth", "hydro", "water: {density: 1025}\n", NULL, 3,
     {"case.yaml:1:1:", "missing required key 'water.depth'"}},
    {"missing water", "hydro", "section: {shape: rectangle, breadth: 1.0, draft: 0.2}\n", NULL, 3,
     {"case.yaml", "missing required key 'water'"}},
    {"missing line key", "mooring",
     MOOR "    - {name: a, fairlead: {x: -0.15, z: -0.1}, anchor: {x: -4.0, z: -2.35}, "
          "length: 4.7}\n",
     NULL, 3, {"case.yaml:4:7:", "missing required key 'mooring.lines[0].weight_in_water'"}},
    {"rectangle without draft", "hydro",
     "water: {depth: 1.0}\nsection: {shape: rectangle, breadth: 1.0}\n" FREQ, NULL, 3,
     {"case.yaml:2:1:", "needs 'breadth' and 'draft'"}},
    {"duplicate top-level key", "hydro", "water: {depth: 1.0}\nwater: {depth: 2.0}\n", NULL, 3,
     {"case.yaml:2:1:", "duplicate key 'water'"}},
    {"duplicate nested key", "hydro", "water: {depth: 1.0, depth: 2.0}\n", NULL, 3,
     {"case.yaml:1:21:", "duplicate key 'water.depth'"}},
    /* ---- wrong types */
    {"string for a number", "hydro", "water: {depth: deep}\n", NULL, 3,
     {"case.yaml:1:9:", "key 'water.depth'", "deep", "wrong type"}},
    {"list for a mapping", "hydro", "water: [1.0, 2.0]\n", NULL, 3,
     {"case.yaml:1:1:", "key 'water'", "expected a mapping", "found a list"}},
    {"number for a list", "hydro", RECT "frequencies: {hz: 0.4}\n", NULL, 3,
     {"case.yaml:4:15:", "key 'frequencies.hz'", "expected a list"}},
    {"list for a scalar", "hydro", RECT FREQ "sea_state: {spectrum: [jonswap], hs: 1, fp_hz: 0.1}\n",
     NULL, 3, {"case.yaml:5:13:", "key 'sea_state.spectrum'", "expected a single value"}},
    {"fraction for a whole number", "hydro", RECT FREQ "fem: {refinement: 1.5}\n", NULL, 3,
     {"case.yaml:5:19:", "key 'fem.refinement' = '1.5'", "whole number"}},
    {"trailing junk in a whole number", "hydro", RECT "frequencies: {from_hz: 0.1, to_hz: 1, count: 5x}\n",
     NULL, 3, {"case.yaml:4:46:", "key 'frequencies.count' = '5x'", "whole number"}},
    /* ---- NaN and infinity */
    {".nan depth", "hydro", "water: {depth: .nan}\n", NULL, 3,
     {"case.yaml:1:9:", "key 'water.depth' = .nan", "not a finite number"}},
    {".inf draft", "hydro",
     "water: {depth: 1.0}\nsection: {shape: rectangle, breadth: 1.0, draft: .inf}\n", NULL, 3,
     {"case.yaml:2:43:", "key 'section.draft' = .inf", "not a finite number"}},
    {".nan in the frequency list", "hydro", RECT "frequencies: {hz: [0.4, .nan]}\n", NULL, 3,
     {"case.yaml:4:25:", "key 'frequencies.hz[1]' = .nan", "not a finite number"}},
    {"plain nan depth", "hydro", "water: {depth: nan}\n", NULL, 3,
     {"case.yaml:1:9:", "key 'water.depth' = nan", "allowed: finite"}},
    /* ---- number tokens (issue 11, point 4): one decimal number, nothing after it, SI */
    {"unit after the depth", "hydro",
     "water:\n  depth: 3 ft\nsection: {shape: rectangle, breadth: 1.0, draft: 0.25}\n" FREQ, NULL,
     3, {"case.yaml:2:3:", "key 'water.depth'", "expected a number in SI units (m)", "got '3 ft'"}},
    {"metres written after the depth", "hydro",
     "water: {depth: 10 m}\nsection: {shape: rectangle, breadth: 1.0, draft: 0.25}\n" FREQ, NULL,
     3, {"case.yaml:1:9:", "key 'water.depth'", "SI units (m)", "got '10 m'"}},
    {"two decimal points", "hydro",
     "water: {depth: 10}\nsection: {shape: rectangle, breadth: 5.0, draft: 2.5.0}\n" FREQ, NULL, 3,
     {"case.yaml:2:43:", "key 'section.draft'", "SI units (m)", "got '2.5.0'"}},
    {"unit after the roll inertia", "hydro",
     RECT FREQ "body: {mass: 150.5, roll_inertia: 5.33 kg m^2, length: 3.78}\n", NULL, 3,
     {"case.yaml:5:21:", "key 'body.roll_inertia'", "SI units (kg m^2)", "got '5.33 kg m^2'"}},
    {"decimal comma", "hydro",
     "water:\n  depth: 1,5\nsection: {shape: rectangle, breadth: 1.0, draft: 0.25}\n" FREQ, NULL, 3,
     {"case.yaml:2:3:", "key 'water.depth'", "got '1,5'", "decimal commas"}},
    {"digit separator", "hydro",
     RECT FREQ "body: {mass: 150_500e-3, roll_inertia: 5.33, length: 3.78}\n", NULL, 3,
     {"case.yaml:5:8:", "key 'body.mass'", "SI units (kg)", "got '150_500e-3'"}},
    {"octal depth", "hydro",
     "water: {depth: 0o17}\nsection: {shape: rectangle, breadth: 1.0, draft: 0.25}\n" FREQ, NULL, 3,
     {"case.yaml:1:9:", "key 'water.depth'", "got '0o17'"}},
    {"hexadecimal draft", "hydro",
     "water: {depth: 1.0}\nsection: {shape: rectangle, breadth: 1.0, draft: 0x1p-2}\n" FREQ, NULL, 3,
     {"case.yaml:2:43:", "key 'section.draft'", "got '0x1p-2'"}},
    {"octal count", "hydro", RECT "frequencies: {from_hz: 0.1, to_hz: 1, count: 0o17}\n", NULL, 3,
     {"case.yaml:4:46:", "key 'frequencies.count' = '0o17'", "whole number"}},
    {"exponent in a whole number", "wavefield",
     WAVES PROBE BREAKWATER COAST "map: {x_min: -100, x_max: 100, y_min: 0, y_max: 500, nx: 1e3, "
     "ny: 10}\n", NULL, 3, {"case.yaml:7:", "key 'map.nx' = '1e3'", "whole number"}},
    {"fraction in the strip count", "hydro",
     RECT FREQ "terminal: {ship: {strips: 10.5}}\n", NULL, 3,
     {"case.yaml:5:", "key 'terminal.ship.strips' = '10.5'", "whole number"}},
    {"unit in the frequency list", "hydro", RECT "frequencies: {hz: [0.4, 1 Hz]}\n", NULL, 3,
     {"case.yaml:4:25:", "key 'frequencies.hz[1]'", "SI units (Hz)", "got '1 Hz'"}},
    {"unit in the period list", "wavefield",
     "water: {depth: 14.0}\nregular: {periods_s: [8 s], directions_deg: [-90.0], height: 2.5}\n"
     PROBE BREAKWATER COAST, NULL, 3,
     {"case.yaml:2:23:", "key 'regular.periods_s[0]'", "SI units (s)", "got '8 s'"}},
    {"alias of a text with a unit", "hydro",
     "probes:\n  - {name: &d 2 m, x: 0, y: 0}\nwater: {depth: *d}\n"
     "section: {shape: rectangle, breadth: 1.0, draft: 0.25}\n" FREQ, NULL, 3,
     {"case.yaml:3:9:", "key 'water.depth'", "got '2 m'"}},
    {"number beyond double", "hydro",
     "water: {depth: 1e999}\nsection: {shape: rectangle, breadth: 1.0, draft: 0.25}\n" FREQ, NULL, 3,
     {"case.yaml:1:9:", "key 'water.depth' = 1e999", "not a finite number"}},
    {"infinity spelt out", "hydro",
     "water: {depth: 1.0}\nsection: {shape: rectangle, breadth: -Infinity, draft: 0.25}\n" FREQ,
     NULL, 3, {"case.yaml:2:29:", "key 'section.breadth' = -Infinity m", "not a finite number"}},
    /* ---- depth and draft */
    {"negative depth", "hydro", "water: {depth: -1.0}\n", NULL, 3,
     {"case.yaml:1:9:", "key 'water.depth' = -1", "above 0 to 11000 m"}},
    {"zero depth", "hydro", "water: {depth: 0}\n", NULL, 3,
     {"case.yaml:1:9:", "key 'water.depth' = 0", "above 0 to 11000 m"}},
    {"draft equal to depth", "hydro",
     "water: {depth: 1.0}\nsection: {shape: rectangle, breadth: 1.0, draft: 1.0}\n" FREQ, NULL, 4,
     {"case.yaml:2:43:", "key 'section.draft' = 1 m", "draft < depth"}},
    {"draft above depth", "hydro",
     "water: {depth: 1.0}\nsection: {shape: rectangle, breadth: 1.0, draft: 2.5}\n" FREQ, NULL, 4,
     {"case.yaml:2:43:", "key 'section.draft' = 2.5 m", "water depth 1 m"}},
    /* ---- frequencies */
    {"zero frequency", "hydro", RECT "frequencies: {hz: [0.0]}\n", NULL, 3,
     {"case.yaml:4:20:", "key 'frequencies.hz[0]' = 0", "> 0 Hz"}},
    {"negative frequency", "hydro", RECT "frequencies: {hz: [-0.5]}\n", NULL, 3,
     {"case.yaml:4:20:", "key 'frequencies.hz[0]' = -0.5", "> 0 Hz"}},
    {"unsorted frequencies", "hydro", RECT "frequencies: {hz: [0.5, 0.4]}\n", NULL, 3,
     {"case.yaml:4:25:", "key 'frequencies.hz[1]' = 0.4", "strictly increasing"}},
    {"duplicate frequencies", "hydro", RECT "frequencies: {hz: [0.5, 0.5]}\n", NULL, 3,
     {"case.yaml:4:25:", "key 'frequencies.hz[1]' = 0.5", "without duplicates"}},
    {"empty frequency list", "hydro", RECT "frequencies: {hz: []}\n", NULL, 3,
     {"case.yaml:4:15:", "key 'frequencies.hz'", "list is empty"}},
    {"range to below from", "hydro", RECT "frequencies: {from_hz: 0.5, to_hz: 0.4, count: 10}\n",
     NULL, 3, {"case.yaml:4:29:", "key 'frequencies.to_hz' = 0.4", "must be > from_hz = 0.5"}},
    {"range of count 1", "hydro", RECT "frequencies: {from_hz: 0.4, to_hz: 0.5, count: 1}\n", NULL,
     3, {"case.yaml:4:41:", "key 'frequencies.count' = 1", "allowed 2 to 100000"}},
    {"incomplete range", "hydro", RECT "frequencies: {from_hz: 0.4, to_hz: 0.5}\n", NULL, 3,
     {"case.yaml:4:1:", "needs all of 'from_hz', 'to_hz', 'count'"}},
    {"list and range", "hydro", RECT "frequencies: {hz: [0.4], from_hz: 0.4, to_hz: 0.5, count: 3}\n",
     NULL, 3, {"case.yaml:4:1:", "not both"}},
    {"no frequencies for hydro", "hydro", RECT, NULL, 3, {"case.yaml", "needs 'frequencies'"}},
    /* ---- enumerations: the allowed values are listed */
    {"unknown method", "hydro", "water: {depth: 1.0}\nmethod: bem\n", NULL, 3,
     {"case.yaml:2:1:", "key 'method': 'bem'", "one of: fem, eigenfunction"}},
    {"unknown radiation", "hydro", RECT FREQ "fem: {radiation: sponge}\n", NULL, 3,
     {"case.yaml:5:7:", "key 'fem.radiation': 'sponge'", "one of: dtn, damper"}},
    {"unknown spectrum", "hydro", RECT FREQ "sea_state: {spectrum: pm, hs: 1.0, fp_hz: 0.5}\n",
     NULL, 3, {"case.yaml:5:13:", "'pm' is not allowed", "bretschneider, pierson_moskowitz, jonswap"}},
    {"unknown breakwater type", "wavefield",
     WAVES PROBE COAST "breakwater: {length: 800.0, distance_from_coast: 600.0, type: concrete}\n",
     NULL, 3, {"case.yaml:6:57:", "key 'breakwater.type': 'concrete'",
               "one of: rubble_mound, impermeable, floating"}},
    {"unknown coast type", "wavefield", WAVES PROBE BREAKWATER "coast: {type: cliff, slope: \"1:40\"}\n",
     NULL, 3, {"case.yaml:6:9:", "key 'coast.type': 'cliff'", "one of: beach, rocky, given, smooth"}},
    {"unknown section shape", "hydro", "water: {depth: 1.0}\nsection: {shape: circle}\n", NULL, 3,
     {"case.yaml:2:11:", "key 'section.shape': 'circle'", "one of: rectangle, mesh"}},
    {"eigenfunction for a mesh", "hydro",
     "water: {depth: 2.35}\nsection: {shape: mesh, file: x.msh}\nmethod: eigenfunction\n" FREQ,
     NULL, 3, {"case.yaml:3:1:", "key 'method' = eigenfunction", "rectangle sections only"}},
    {"refinement out of range", "hydro", RECT FREQ "fem: {refinement: 7}\n", NULL, 3,
     {"case.yaml:5:7:", "key 'fem.refinement' = 7", "0 to 6"}},
    /* ---- issue 13 keys: drift, environment, design, breaking load */
    {"low-frequency damping zero", "hydro", RECT FREQ "drift: {low_frequency_damping: 0.0}\n",
     NULL, 3, {"case.yaml:5:", "key 'drift.low_frequency_damping' = 0", "of critical"}},
    {"safety factor below 1", "hydro", RECT FREQ "design: {safety_factor: 0.5}\n", NULL, 3,
     {"case.yaml:5:", "key 'design.safety_factor' = 0.5"}},
    {"storm duration zero", "hydro", RECT FREQ "design: {duration_h: 0}\n", NULL, 3,
     {"case.yaml:5:", "key 'design.duration_h' = 0"}},
    {"negative breaking load", "mooring",
     MOOR "    - {name: a, fairlead: {x: -0.15, z: -0.1}, anchor: {x: -4.0, z: -2.35}, "
          "length: 4.7, weight_in_water: 1.09, breaking_load: -5.0}\n",
     NULL, 3, {"case.yaml:4:", "key 'mooring.lines[0].breaking_load' = -5"}},
    /* ---- meshes (tests/meshio/bad/): the case key and the mesh file:line */
    {"truncated mesh", "hydro", MESH("truncated_elements.msh"), NULL, 3,
     {"key 'section.file'", "truncated_elements.msh:", "unexpected end of file"}},
    {"inverted element", "hydro", MESH("inverted_element.msh"), NULL, 3,
     {"key 'section.file'", "inverted_element.msh:", "inverted", "det J"}},
    {"mesh without the body group", "hydro", MESH("missing_body_group.msh"), NULL, 3,
     {"key 'section.file'", "missing_body_group.msh:", "group 'body'"}},
    {"mesh with an unconnected node", "hydro", MESH("node_in_no_element.msh"), NULL, 3,
     {"key 'section.file'", "node_in_no_element.msh:", "in no quadrangle"}},
    {"mesh line in no group", "hydro", MESH("no_group.msh"), NULL, 3,
     {"key 'section.file'", "no_group.msh:", "no physical group"}},
    {"mesh file missing", "hydro",
     "water: {depth: 2.35}\nsection: {shape: mesh, file: no_such_mesh.msh}\n" FREQ, NULL, 5,
     {"key 'section.file'", "no_such_mesh.msh", "cannot open"}},
    /* ---- moorings */
    {"line too short", "mooring",
     MOOR "    - {name: a, fairlead: {x: -0.15, z: -0.1}, anchor: {x: -6.0, z: -2.35}, "
          "length: 4.7, weight_in_water: 1.09}\n",
     NULL, 4, {"line 'a'", "length 4.7 m cannot reach its anchor", "axial_stiffness"}},
    {"anchor above fairlead", "mooring",
     MOOR "    - {name: a, fairlead: {x: -0.15, z: -2.5}, anchor: {x: -4.0, z: -2.35}, "
          "length: 4.7, weight_in_water: 1.09}\n",
     NULL, 4, {"case.yaml:4:66:", "line 'a'", "is not below the fairlead"}},
    {"anchor below the sea bed", "mooring",
     MOOR "    - {name: a, fairlead: {x: -0.15, z: -0.1}, anchor: {x: -4.0, z: -3.0}, "
          "length: 4.7, weight_in_water: 1.09}\n",
     NULL, 4, {"case.yaml:4:66:", "below the sea bed (z = -2.35 m)"}},
    {"duplicate line names", "mooring",
     MOOR LINE_A "    - {name: a, fairlead: {x: 0.15, z: -0.1}, anchor: {x: 4.0, z: -2.35}, "
                 "length: 4.7, weight_in_water: 1.09}\n",
     NULL, 3, {"case.yaml:5:8:", "line name 'a' is used twice"}},
    {"comma in a line name", "mooring",
     MOOR "    - {name: 'a,b', fairlead: {x: -0.15, z: -0.1}, anchor: {x: -4.0, z: -2.35}, "
          "length: 4.7, weight_in_water: 1.09}\n",
     NULL, 3, {"case.yaml:4:8:", "line name 'a,b'", "commas"}},
    {"weightless line", "mooring",
     MOOR "    - {name: a, fairlead: {x: -0.15, z: -0.1}, anchor: {x: -4.0, z: -2.35}, "
          "length: 4.7, weight_in_water: 0}\n",
     NULL, 3, {"case.yaml:4:90:", "key 'mooring.lines[0].weight_in_water' = 0", "above 0"}},
    {"mooring without lines", "mooring", "water: {depth: 2.35}\nmooring: {lines: []}\n", NULL, 3,
     {"case.yaml", "needs 'mooring: {lines: [...]}'"}},
    {"line as a list", "mooring",
     MOOR LINE_A "    - {name: b, fairlead: [1, 2], anchor: {x: -4.0, z: -2.35}, length: 4.7, "
                 "weight_in_water: 1}\n",
     NULL, 3, {"case.yaml:5:17:", "key 'mooring.lines[1].fairlead'", "expected a mapping"}},
    /* ---- sea states */
    {"zero significant height", "hydro",
     RECT FREQ "sea_state: {spectrum: bretschneider, hs: 0, fp_hz: 0.5}\n", NULL, 3,
     {"case.yaml:5:38:", "key 'sea_state.hs' = 0", "above 0 to 100 m"}},
    {"zero height, wave field", "wavefield",
     "water: {depth: 14.0}\nsea_state: {spectrum: jonswap, hs: 0.0, tp_s: 10}\n" PROBE
         BREAKWATER COAST,
     NULL, 3, {"case.yaml:2:32:", "sea_state.hs = 0 m", "(0, 30)"}},
    {"gamma without jonswap", "hydro",
     RECT FREQ "sea_state: {spectrum: bretschneider, hs: 1.0, fp_hz: 0.5, gamma: 2}\n", NULL, 3,
     {"case.yaml:5:59:", "'gamma' applies to spectrum: jonswap only"}},
    {"zero regular height", "wavefield",
     "water: {depth: 14.0}\nregular: {periods_s: [8.0], directions_deg: [-90.0], height: 0}\n"
         PROBE BREAKWATER COAST,
     NULL, 3, {"case.yaml:2:", "regular.height = 0 m"}},
    {"no regular periods", "wavefield",
     "water: {depth: 14.0}\nregular: {periods_s: [], directions_deg: [-90.0], height: 2}\n" PROBE
         BREAKWATER COAST,
     NULL, 3, {"case.yaml:2:11:", "key 'regular.periods_s'", "0 entries, at least 1"}},
    /* issue 11: the key the user wrote, and a peak outside the sweep said before computing */
    {"zero peak period", "hydro", RECT FREQ "sea_state: {spectrum: jonswap, hs: 1.0, tp_s: 0}\n",
     NULL, 3, {"case.yaml:5:41:", "key 'sea_state.tp_s' = 0 s", "0.01 to 10000 s"}},
    {"peak far above the sweep", "motion",
     RECT FREQ "body: {mass: 250, roll_inertia: 5, length: 1}\n"
     "sea_state: {spectrum: bretschneider, hs: 0.05, fp_hz: 4.5}\n",
     NULL, 3, {"case.yaml:6:48:", "sea_state.fp_hz = 4.5 Hz", "outside the frequency sweep 0.4 to "
               "0.4 Hz", "1.8 to 27 Hz"}},
    {"peak period below the sweep", "motion",
     RECT FREQ "body: {mass: 250, roll_inertia: 5, length: 1}\n"
     "sea_state: {spectrum: jonswap, hs: 0.05, tp_s: 8}\n",
     NULL, 3, {"case.yaml:6:42:", "sea_state.tp_s = 8 s (peak 0.125 Hz)", "outside the frequency "
               "sweep"}},
    {"body unstable in roll", "motion",
     RECT FREQ "body: {mass: 250, centre_of_gravity: {x: 0, z: 0.5}, roll_inertia: 5, length: 1}\n",
     NULL, 4, {"case.yaml:5:45:", "body.centre_of_gravity.z = 0.5 m", "unstable in roll",
               "GM = -"}},
    /* issue 11: a sweep whose mesh would exceed fem.max_unknowns is refused before meshing */
    {"marina pontoon swept in rad/s", "hydro",
     "water: {depth: 10.0}\nsection: {shape: rectangle, breadth: 12.0, draft: 2.5}\n"
     "frequencies: {from_hz: 0.1, to_hz: 3.8, count: 200}\n", NULL, 3,
     {"case.yaml:3:1:", "3.8 Hz", "5.74e+05 unknowns", "default fem.max_unknowns = "}},
    {"frequency of 1e5 Hz", "hydro",
     "water: {depth: 10.0}\nsection: {shape: rectangle, breadth: 2.5, draft: 0.6}\n"
     "frequencies: {hz: [1e5]}\n", NULL, 3,
     {"case.yaml:3:1:", "100000 Hz", "beyond the mesher's 4000 per direction"}},
    {"stated unknowns limit", "hydro",
     "water: {depth: 2.35}\nsection: {shape: rectangle, breadth: 0.4, draft: 0.1}\n"
     "frequencies: {hz: [2.0]}\nfem: {max_unknowns: 1000}\n", NULL, 3,
     {"case.yaml:3:1:", "above fem.max_unknowns = 1000", "raise fem.max_unknowns"}},
    /* issue 11: a Gmsh mesh is size-checked before it is read into memory: its declared node
     * count against fem.max_unknowns (a tiny file declaring 3e8 nodes: the reader would have
     * said 'unexpected end of file' after reading it all) */
    {"Gmsh mesh above the stated unknowns limit", "hydro",
     "water: {depth: 2.35}\nsection: {shape: mesh, file: @SRC@/mesh/flume_pontoon.msh}\n"
     "frequencies: {hz: [0.5]}\nfem: {max_unknowns: 1000}\n", NULL, 3,
     {"key 'section.file'", "flume_pontoon.msh: the mesh declares 11993 nodes",
      "above fem.max_unknowns = 1000", "raise fem.max_unknowns"}},
    {"Gmsh mesh declaring 3e8 nodes", "motion",
     "water: {depth: 2.35}\nsection: {shape: mesh, file: @SRC@/tests/cli/declares_300M_nodes.msh}\n"
     "frequencies: {hz: [0.5]}\nbody: {mass: 40, roll_inertia: 0.5, length: 1}\n", NULL, 3,
     {"key 'section.file'", "declares 300000000 nodes", "about 1.5e+03 GB",
      "above the default fem.max_unknowns = "}},
    {"negative unknowns limit", "hydro", RECT FREQ "fem: {max_unknowns: -5}\n", NULL, 3,
     {"case.yaml:5:7:", "key 'fem.max_unknowns' = -5"}},
    /* issue 15.15: terminal messages name the case keys, at their file:line:column */
    {"terminal wire stiffness", "hydro", RECT20 FREQ "terminal:\n  mooring: {wire_axial_stiffness: 1}\n",
     NULL, 3, {"case.yaml:6:13:", "terminal.mooring.wire_axial_stiffness = 1", "must be in [1e+06"}},
    {"terminal strip count", "hydro", RECT20 FREQ "terminal:\n  ship: {strips: 2}\n", NULL, 3,
     {"case.yaml:6:10:", "terminal.ship.strips = 2", "[4, 200]"}},
    {"terminal transfer count", "hydro", RECT20 FREQ "terminal:\n  transfer: {count: 0}\n", NULL, 3,
     {"case.yaml:6:14:", "terminal.transfer.count = 0"}},
    {"terminal in deep water", "hydro",
     "water: {depth: 300}\nsection: {shape: rectangle, breadth: 1.0, draft: 0.25}\n" FREQ
     "terminal: {threads: 1}\n", NULL, 3, {"case.yaml:1:9:", "water.depth = 300", "[1, 200]"}},
    /* ---- slopes */
    {"slope with zero run", "wavefield",
     WAVES PROBE COAST "breakwater: {length: 800.0, distance_from_coast: 600.0, seaward_slope: '1:0'}\n",
     NULL, 3, {"case.yaml:6:57:", "key 'breakwater.seaward_slope' = '1:0'", "'1:40'"}},
    {"slope in words", "wavefield",
     WAVES PROBE COAST "breakwater: {length: 800.0, distance_from_coast: 600.0, seaward_slope: steep}\n",
     NULL, 3, {"case.yaml:6:57:", "'steep'", "rise:run, both > 0"}},
    {"negative coast slope", "wavefield", WAVES PROBE BREAKWATER "coast: {type: beach, slope: '-1:40'}\n",
     NULL, 3, {"case.yaml:6:22:", "key 'coast.slope' = '-1:40'", "tan(angle) > 0"}},
    {"slope with two colons", "wavefield", WAVES PROBE BREAKWATER "coast: {type: rocky, slope: '1:40:2'}\n",
     NULL, 3, {"case.yaml:6:22:", "key 'coast.slope' = '1:40:2'"}},
    /* ---- probes and wave-field set-up */
    {"comma in a probe name", "wavefield",
     WAVES "probes:\n  - {name: 'bow,port', x: 0.0, y: 350.0}\n" BREAKWATER COAST, NULL, 3,
     {"case.yaml:4:6:", "key 'probes[0].name'", "no commas"}},
    {"nan probe position", "wavefield",
     WAVES "probes:\n  - {name: bow, x: nan, y: 350.0}\n" BREAKWATER COAST, NULL, 3,
     {"case.yaml:4:", "key 'probes[0].x' = nan m"}},
    {"breakwater without coast", "wavefield", WAVES PROBE BREAKWATER, NULL, 3,
     {"case.yaml:5:1:", "needs a 'coast'"}},
    {"floating breakwater without body", "wavefield",
     WAVES PROBE COAST "breakwater: {length: 800.0, distance_from_coast: 600.0, type: floating}\n",
     NULL, 3, {"case.yaml:6:57:", "'floating'", "'section', 'body' and 'mooring'"}},
    {"negative breakwater length", "wavefield",
     WAVES PROBE COAST "breakwater: {length: -800.0, distance_from_coast: 600.0, crest_height: 2.0, "
     "crest_width: 10.0, seaward_slope: '1:1.5'}\n", NULL, 3,
     {"case.yaml:6:14:", "breakwater.length = -800 m", "(0, 100000]"}},
    {"rubble-mound breakwater without its crest", "wavefield",
     WAVES PROBE COAST "breakwater: {length: 800.0, distance_from_coast: 600.0}\n", NULL, 3,
     {"case.yaml:6:1:", "needs 'crest_height' (m), 'crest_width' (m) and 'seaward_slope'"}},
    {"wave field without breakwater", "wavefield", WAVES PROBE, NULL, 3,
     {"case.yaml", "needs 'breakwater', 'coast'"}},
    /* ---- the command line and files */
    {"no -o", "hydro", RECT FREQ, "@CASE@", 2, {"leeward hydro:", "no output directory given (-o DIR)"}},
    {"-o without a folder", "hydro", RECT FREQ, "@CASE@ -o", 2, {"-o needs a directory"}},
    {"unknown command", "frobnicate", RECT FREQ, NULL, 2, {"unknown command 'frobnicate'"}},
    {"unknown option", "hydro", RECT FREQ, "@CASE@ -o @OUT@ --bogus", 2,
     {"unknown option '--bogus'", "leeward hydro --help"}},
    {"no case file", "hydro", NULL, "-o @OUT@", 2, {"leeward hydro: no case file given"}},
    {"two case files", "hydro", RECT FREQ, "@CASE@ @CASE@ -o @OUT@", 2,
     {"more than one case file given"}},
    {"case file missing", "hydro", NULL, "@OUT@/../no_such_case.yaml -o @OUT@", 5,
     {"cannot open case file", "no_such_case.yaml", "No such file"}},
    {"output under a regular file", "hydro", RECT FREQ, "@CASE@ -o @FILE@/out -q", 5,
     {"cannot create output directory", "Not a directory"}},
    {"output is a regular file", "hydro", RECT FREQ, "@CASE@ -o @FILE@ -q", 5,
     {"output path", "is not a directory"}},
    {"run stops before writing moorings", "run",
     "water: {depth: 2.35}\nsection: {shape: mesh, file: no_such_mesh.msh}\n" FREQ
     "mooring:\n  lines:\n" LINE_A,
     NULL, 5, {"key 'section.file'", "cannot open"}},
    /* issue 12: damping and waves.height */
#define BODY12 "body: {mass: 250, roll_inertia: 5, length: 1}\n"
    {"negative linear damping", "motion", RECT FREQ BODY12 "damping: {linear: {roll: -1}}\n",
     NULL, 3, {"case.yaml:6:", "key 'damping.linear.roll'", "out of range", "0 to"}},
    {"NaN quadratic damping", "motion", RECT FREQ BODY12 "damping: {quadratic: {sway: .nan}}\n",
     NULL, 3, {"case.yaml:6:", "key 'damping.quadratic.sway'", "not a finite number"}},
    {"infinite quadratic damping", "motion", RECT FREQ BODY12
     "damping: {quadratic: {heave: .inf}}\n", NULL, 3,
     {"case.yaml:6:", "key 'damping.quadratic.heave'", "not a finite number"}},
    {"unknown viscous model", "motion", RECT FREQ BODY12 "damping: {viscous: eddies}\n", NULL, 3,
     {"case.yaml:6:", "damping.viscous", "separation"}},
    {"wave height zero", "motion", RECT FREQ BODY12 "waves: {height: 0}\n", NULL, 3,
     {"case.yaml:6:", "key 'waves.height'", "> 0 m"}},
    {"wave height above depth-limited breaking", "motion", RECT FREQ BODY12
     "waves: {height: 0.9}\n", NULL, 4, {"case.yaml:6:", "key 'waves.height'", "0.78 h"}},
    {"wave height above steepness breaking", "motion",
     RECT "frequencies: {hz: [2.0]}\n" BODY12 "waves: {height: 0.1}\n", NULL, 4,
     {"case.yaml:6:", "key 'waves.height'", "H/L", "0.142"}},
    {"corner above the waterline", "motion", RECT FREQ BODY12
     "damping: {viscous: separation, corners: [{x: -0.5, z: 0.1}, {x: 0.5, z: -0.25}]}\n",
     NULL, 3, {"case.yaml:6:", "key 'damping.corners[0].z'", "below the waterline"}},
    {"a single corner", "motion", RECT FREQ BODY12
     "damping: {viscous: separation, corners: [{x: -0.5, z: -0.25}]}\n", NULL, 3,
     {"case.yaml:6:", "damping.corners", "at least two"}},
    {"corners without the separation model", "motion", RECT FREQ BODY12
     "damping: {corners: [{x: -0.5, z: -0.25}, {x: 0.5, z: -0.25}]}\n", NULL, 3,
     {"case.yaml:6:", "damping.corners", "separation"}},
    {"quadratic damping without an amplitude", "motion",
     RECT FREQ BODY12 "damping: {quadratic: {roll: 1}}\n", NULL, 3,
     {"quadratic damping", "waves: {height: H}", "sea_state"}},
};
#define N_CATALOGUE ((int)(sizeof catalogue / sizeof catalogue[0]))

static const char *exe, *source_root;

/* text with every `token` replaced by `value` (into out). */
static void replace_all(const char *text, const char *token, const char *value, char *out,
                        size_t size)
{
    size_t n = 0, lt = strlen(token), lv = strlen(value);
    out[0] = '\0';
    while (*text && n + 1 < size) {
        if (!strncmp(text, token, lt) && n + lv < size) {
            memcpy(out + n, value, lv);
            n += lv;
            text += lt;
        } else {
            out[n++] = *text++;
        }
    }
    out[n] = '\0';
}

/* Run leeward COMMAND ARGS in dir; exit code, stdout and stderr (caller frees). */
static int run_leeward(const char *dir, const char *command, const char *args, char **out,
                       char **err)
{
    char case_path[1200], out_path[1200], file_path[1200], a1[4096], a2[4096], a3[4096];
    snprintf(case_path, sizeof case_path, "%s/case.yaml", dir);
    snprintf(out_path, sizeof out_path, "%s/out", dir);
    snprintf(file_path, sizeof file_path, "%s/regular_file", dir);
    replace_all(args, "@CASE@", case_path, a1, sizeof a1);
    replace_all(a1, "@OUT@", out_path, a2, sizeof a2);
    replace_all(a2, "@FILE@", file_path, a3, sizeof a3);
    char *argv[40];
    int n = 0;
    argv[n++] = (char *)command;
    for (char *tok = strtok(a3, " "); tok && n < 39; tok = strtok(NULL, " "))
        argv[n++] = tok;
    char so[1200], se[1200];
    snprintf(so, sizeof so, "%s/stdout.txt", dir);
    snprintf(se, sizeof se, "%s/stderr.txt", dir);
    pid_t pid = cli_start(exe, argv, n, so, se);
    int code = cli_wait(pid, 60.0);
    *out = cli_read_file(so, NULL);
    *err = cli_read_file(se, NULL);
    if (!*out)
        *out = calloc(1, 1);
    if (!*err)
        *err = calloc(1, 1);
    remove(so);
    remove(se);
    return code;
}

/* One catalogue entry; returns 1 when every check holds (else prints one line). */
static int check_entry(const char *root, int index, const bad_input *b)
{
    char dir[1100];
    snprintf(dir, sizeof dir, "%s/case%02d", root, index);
    mkdir(dir, 0755);
    char path[1200], text[8192];
    if (b->yaml) {
        snprintf(path, sizeof path, "%s/case.yaml", dir);
        replace_all(b->yaml, "@SRC@", source_root, text, sizeof text);
        cli_write_file(path, text, strlen(text));
    }
    snprintf(path, sizeof path, "%s/regular_file", dir);
    cli_write_file(path, "not a folder\n", 13);

    char *out = NULL, *err = NULL;
    int code = run_leeward(dir, b->command, b->args ? b->args : "@CASE@ -o @OUT@ -q", &out, &err);

    char problem[512] = "";
    /* the message is the first line of stderr; the rest may only be help text */
    char first[2048];
    snprintf(first, sizeof first, "%.*s", (int)strcspn(err, "\n"), err);
    int error_lines = 0;
    for (const char *p = err; (p = strstr(p, "error")) != NULL; ++p)
        error_lines++;
    if (code != b->exit_code)
        snprintf(problem, sizeof problem, "exit code %d, want %d", code, b->exit_code);
    else if (cli_has_crash_report(err) || cli_has_crash_report(out))
        snprintf(problem, sizeof problem, "crash or sanitizer report");
    else if (strncmp(first, "leeward", 7) != 0)
        snprintf(problem, sizeof problem, "stderr does not start with the leeward message");
    else if (error_lines > 1)
        snprintf(problem, sizeof problem, "more than one error message");
    else if (out[0] && b->exit_code != 2)
        snprintf(problem, sizeof problem, "printed to stdout on failure: '%.60s'", out);
    for (int k = 0; !problem[0] && k < 4 && b->expect[k]; ++k)
        if (!strstr(first, b->expect[k]))
            snprintf(problem, sizeof problem, "message lacks \"%s\"", b->expect[k]);
    if (!problem[0]) {
        char names[1024];
        snprintf(path, sizeof path, "%s/out", dir);
        int n = cli_output_entries(path, names, sizeof names);
        if (n > 0)
            snprintf(problem, sizeof problem, "output folder not empty: %.400s", names);
        /* nothing else beside what the test wrote (case.yaml, regular_file, out/) */
        n = cli_output_entries(dir, names, sizeof names);
        int expected = (b->yaml ? 1 : 0) + 1 + (cli_output_entries(path, NULL, 0) >= 0 ? 1 : 0);
        if (!problem[0] && n != expected)
            snprintf(problem, sizeof problem, "unexpected files in the run folder: %.400s", names);
        struct stat st;
        snprintf(path, sizeof path, "%s/regular_file", dir);
        if (!problem[0] && (stat(path, &st) != 0 || !S_ISREG(st.st_mode) || st.st_size != 13))
            snprintf(problem, sizeof problem, "the regular file was changed");
    }
    if (problem[0])
        printf("FAIL bad input %d '%s' (%s): %s; stderr: %s\n", index, b->name, b->command,
               problem, first);
    free(out);
    free(err);
    return problem[0] == '\0';
}

static int count_lines(const char *text)
{
    int n = 0;
    for (; *text; ++text)
        n += *text == '\n';
    return n;
}

/* A valid run over an existing output folder: failing runs leave the previous
 * coefficients.csv byte-identical (and add nothing); a later valid run replaces it whole. */
static void check_atomic_replacement(const char *root)
{
    char dir[1100], path[1200], csv[1200];
    snprintf(dir, sizeof dir, "%s/atomic", root);
    mkdir(dir, 0755);
    snprintf(path, sizeof path, "%s/case.yaml", dir);
    snprintf(csv, sizeof csv, "%s/out/coefficients.csv", dir);
    char *out, *err;

    static const char first_case[] = RECT "frequencies: {hz: [0.3, 0.4]}\n";
    cli_write_file(path, first_case, strlen(first_case));
    int code = run_leeward(dir, "hydro", "@CASE@ -o @OUT@ -q", &out, &err);
    CHECK("atomic: first valid run exits 0", code == 0);
    free(out);
    free(err);
    size_t before_len = 0;
    char *before = cli_read_file(csv, &before_len);
    CHECK("atomic: first run wrote coefficients.csv with a header and 2 rows",
          before && count_lines(before) == 3);
    /* the run's whole set: coefficients.csv, summary.md and, with gnuplot, its plots */
    char first_dir[1200], first_names[1024];
    snprintf(first_dir, sizeof first_dir, "%s/out", dir);
    int n_first = cli_output_entries(first_dir, first_names, sizeof first_names);
    CHECK("atomic: first run wrote summary.md beside coefficients.csv",
          strstr(first_names, "summary.md") != NULL);

    /* fails while computing (after the folder was prepared) */
    static const char failing_mesh[] =
        "water: {depth: 2.35}\nsection: {shape: mesh, file: no_such_mesh.msh}\n" FREQ;
    /* fails in the case reader */
    static const char failing_yaml[] = RECT "frequencies: {hz: [0.5, 0.4]}\n";
    /* run: the mooring lines are fine, the hydrodynamics fail: no mooring files either */
    static const char failing_run[] =
        "water: {depth: 2.35}\nsection: {shape: mesh, file: no_such_mesh.msh}\n" FREQ
        "mooring:\n  lines:\n" LINE_A;
    const char *failing[] = {failing_mesh, failing_yaml, failing_run};
    const char *commands[] = {"hydro", "hydro", "run"};
    const int codes[] = {5, 3, 5};
    for (int i = 0; i < 3; ++i) {
        cli_write_file(path, failing[i], strlen(failing[i]));
        code = run_leeward(dir, commands[i], "@CASE@ -o @OUT@ -q", &out, &err);
        char what[160];
        snprintf(what, sizeof what, "atomic: failing run %d exits %d (got %d)", i, codes[i], code);
        CHECK(what, code == codes[i]);
        free(out);
        free(err);
        size_t len = 0;
        char *now = cli_read_file(csv, &len);
        snprintf(what, sizeof what, "atomic: failing run %d left coefficients.csv intact", i);
        CHECK(what, now && before && len == before_len && !memcmp(now, before, len));
        free(now);
        char names[1024];
        snprintf(what, sizeof what, "atomic: failing run %d added no file", i);
        char out_dir[1200];
        snprintf(out_dir, sizeof out_dir, "%s/out", dir);
        int n = cli_output_entries(out_dir, names, sizeof names);
        CHECK(what, n == n_first && !strstr(names, ".tmp."));
        if (n != n_first)
            printf("  output folder holds: %s (after the first run: %s)\n", names, first_names);
    }

    static const char second_case[] = RECT "frequencies: {hz: [0.3, 0.4, 0.5, 0.6]}\n";
    cli_write_file(path, second_case, strlen(second_case));
    code = run_leeward(dir, "hydro", "@CASE@ -o @OUT@ -q", &out, &err);
    CHECK("atomic: second valid run exits 0", code == 0);
    free(out);
    free(err);
    char *after = cli_read_file(csv, NULL);
    CHECK("atomic: second run replaced coefficients.csv whole (header and 4 rows)",
          after && count_lines(after) == 5);
    CHECK("atomic: the replaced file starts with the same header line",
          after && before && !strncmp(after, before, strcspn(before, "\n") + 1));
    char out_dir[1200], names[1024];
    snprintf(out_dir, sizeof out_dir, "%s/out", dir);
    CHECK("atomic: no temporary file left",
          cli_output_entries(out_dir, names, sizeof names) == n_first && !strstr(names, ".tmp."));
    free(before);
    free(after);
}

/* The number forms the case reader accepts (README, "Case file reference": '+5', '5.',
 * '.5', '1e3', quoted or not, through an alias) read as the same numbers: the outputs are
 * byte-identical to those of the plain spelling. */
static void check_number_forms(const char *root)
{
    static const char plain[] = RECT FREQ;
    static const char spelt[] = "water: {depth: &h +1.}\n"
                                "section: {shape: rectangle, breadth: *h, draft: \".25\"}\n"
                                "method: eigenfunction\n"
                                "frequencies: {hz: [4E-1]}\n";
    const char *cases[2] = {plain, spelt};
    char *csv[2] = {NULL, NULL};
    for (int i = 0; i < 2; ++i) {
        char dir[1100], path[1200];
        snprintf(dir, sizeof dir, "%s/forms%d", root, i);
        mkdir(dir, 0755);
        snprintf(path, sizeof path, "%s/case.yaml", dir);
        cli_write_file(path, cases[i], strlen(cases[i]));
        char *out, *err;
        int code = run_leeward(dir, "hydro", "@CASE@ -o @OUT@ -q", &out, &err);
        char what[200];
        snprintf(what, sizeof what, "number forms: case %d exits 0 (got %d: %.100s)", i, code, err);
        CHECK(what, code == 0);
        free(out);
        free(err);
        snprintf(path, sizeof path, "%s/out/coefficients.csv", dir);
        csv[i] = cli_read_file(path, NULL);
    }
    CHECK("number forms: '+1.', an alias, '\".25\"', '4E-1' give the outputs of 1.0, 1.0, 0.25, 0.4",
          csv[0] && csv[1] && !strcmp(csv[0], csv[1]));
    free(csv[0]);
    free(csv[1]);
}

/* Nothing on stdout before a refusal (issue 11): `compare` of a case that names no flume
 * configuration printed its table header, then refused.  main() now holds a command's
 * stdout until it succeeds.  (Should compare come to accept such a case, it exits 0 and
 * the check below has nothing to test: it is then reported, not failed.) */
static void check_no_stdout_before_refusal(const char *root)
{
    char dir[1100], path[1200];
    snprintf(dir, sizeof dir, "%s/stdout_refusal", root);
    mkdir(dir, 0755);
    snprintf(path, sizeof path, "%s/case.yaml", dir);
    static const char text[] = RECT FREQ "body: {mass: 250, roll_inertia: 5, length: 1}\n";
    cli_write_file(path, text, strlen(text));
    char *out, *err;
    int code = run_leeward(dir, "compare", "@CASE@ -o @OUT@", &out, &err);
    if (code == 0) {
        printf("note: compare accepts a case without a configuration now; stdout check skipped\n");
    } else {
        char what[300];
        snprintf(what, sizeof what, "a refused compare (exit %d) printed nothing on stdout "
                 "(got '%.80s')", code, out);
        CHECK(what, out[0] == '\0');
    }
    free(out);
    free(err);
}

/* issue 15.15: the case allows 64 mooring lines and motion refused more than 32.  A
 * motion run with 64 lines of 63-character names: exit 0, and rao.csv carries a tension
 * column for every line (names built here, so the header is checked independently). */
static void check_many_lines(const char *root)
{
    char dir[1100], path[1200];
    snprintf(dir, sizeof dir, "%s/many_lines", root);
    mkdir(dir, 0755);
    snprintf(path, sizeof path, "%s/case.yaml", dir);
    static char text[32768];
    int n = snprintf(text, sizeof text,
                     "water: {depth: 1.0}\n"
                     "section: {shape: rectangle, breadth: 1.0, draft: 0.25}\n"
                     "method: eigenfunction\neigenfunction: {modes: 30}\n" FREQ
                     "body: {mass: 250, roll_inertia: 5, length: 1}\nmooring:\n  lines:\n");
    char names[64][64];
    for (int i = 0; i < 64; ++i) {
        /* 63 characters: "line_NN_" and padding */
        snprintf(names[i], sizeof names[i], "line_%02d_%.55s", i,
                 "abcdefghijklmnopqrstuvwxyzabcdefghijklmnopqrstuvwxyzabcdefghij");
        double side = i % 2 ? 1.0 : -1.0;
        n += snprintf(text + n, sizeof text - (size_t)n,
                      "    - {name: %s, fairlead: {x: %g, z: -0.25}, anchor: {x: %g, z: -1.0}, "
                      "length: 2.8, weight_in_water: 0.05}\n",
                      names[i], 0.5 * side, 3.0 * side);
    }
    cli_write_file(path, text, (size_t)n);
    char *out, *err;
    int code = run_leeward(dir, "motion", "@CASE@ -o @OUT@ -q", &out, &err);
    char what[300];
    snprintf(what, sizeof what, "64 mooring lines: motion exits 0 (got %d: %.150s)", code, err);
    CHECK(what, code == 0);
    free(out);
    free(err);
    snprintf(path, sizeof path, "%s/out/rao.csv", dir);
    char *csv = cli_read_file(path, NULL);
    int found = 0;
    for (int i = 0; csv && i < 64; ++i) {
        char col[200];
        snprintf(col, sizeof col, ",tension_%.63s,", names[i]);
        found += strstr(csv, col) != NULL;
    }
    snprintf(what, sizeof what, "64 mooring lines: rao.csv has all 64 tension columns (%d)", found);
    CHECK(what, found == 64);
    free(csv);
}

/* --write-corpus DIR: the catalogue's case files as fuzzing seeds (bad_NN.yaml). */
static int write_corpus(const char *dir)
{
    for (int i = 0; i < N_CATALOGUE; ++i) {
        if (!catalogue[i].yaml || !catalogue[i].yaml[0])
            continue;
        char path[1200], text[8192];
        snprintf(path, sizeof path, "%s/bad_%02d.yaml", dir, i);
        replace_all(catalogue[i].yaml, "@SRC@", "../..", text, sizeof text);
        if (cli_write_file(path, text, strlen(text)) != 0) {
            perror(path);
            return 1;
        }
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc == 3 && !strcmp(argv[1], "--write-corpus"))
        return write_corpus(argv[2]);
    if (argc < 3) {
        fprintf(stderr, "usage: %s LEEWARD_EXE SOURCE_ROOT | --write-corpus DIR\n", argv[0]);
        return 2;
    }
    exe = argv[1];
    source_root = argv[2];
    char root[1024];
    if (cli_mkdtemp(root, sizeof root, "bad_inputs") != 0) {
        perror("mkdtemp");
        return 1;
    }
    int ok = 0;
    for (int i = 0; i < N_CATALOGUE; ++i) {
        if (check_entry(root, i, &catalogue[i])) {
            ok++;
            lw_test_passed++;
        } else {
            lw_test_failed++;
        }
    }
    printf("catalogue: %d of %d bad inputs refused as documented\n", ok, N_CATALOGUE);
    check_atomic_replacement(root);
    check_number_forms(root);
    check_no_stdout_before_refusal(root);
    check_many_lines(root);
    CHECK("the catalogue has at least 45 entries", N_CATALOGUE >= 45);
    if (!lw_test_failed)
        cli_rm_rf(root);
    else
        printf("run folders kept in %s\n", root);
    return lw_test_finish("bad_inputs");
}
