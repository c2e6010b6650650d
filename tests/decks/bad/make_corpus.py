#!/usr/bin/env python3
# make_corpus.py: writes the bad-deck corpus (NAME.inp + NAME.expect, one defect each) into the
# folder given as argument. The committed files are the reference; rerun this only to regenerate
# them all (python3 tests/decks/bad/make_corpus.py tests/decks/bad), then run t501_deck_bad.
# A line marked "@@" in a case is the line the message must name; the marker is stripped.
import os, sys
out = sys.argv[1]
BASE = """*NODE
1, 0, 0, 0
2, 1, 0, 0
3, 1, 1, 0
4, 0, 1, 0
*ELEMENT, TYPE=M3D4, ELSET=SKIN
1, 1, 2, 3, 4
*MATERIAL, NAME=CLOTH
*ELASTIC
1e6, 0.3
*DENSITY
1
*MEMBRANE SECTION, ELSET=SKIN, MATERIAL=CLOTH
0.001
*BOUNDARY
1, 1, 3
*STEP
*DYNAMIC
0.01, 1
*DLOAD
SKIN, P, 1
*END STEP""".split("\n")
# base line numbers below are 1-based in BASE (the header comment is added on top)
CABLE = """*NODE
1, 0, 0, 0
2, 1, 0, 0
*ELEMENT, TYPE=T3D2, ELSET=WIRE
1, 1, 2
*MATERIAL, NAME=STEEL
*ELASTIC
2e11, 0.3
*SOLID SECTION, ELSET=WIRE, MATERIAL=STEEL
1e-4
*BOUNDARY
1, 1, 3
*STEP
*STATIC
0.1, 1
*CLOAD
2, 1, 10
*END STEP""".split("\n")

def mk(base, sub=None, ins=None, dele=()):
    sub = sub or {}; ins = ins or {}
    res = []
    for i, l in enumerate(base, 1):
        if i in dele: continue
        res.append(sub.get(i, l))
        for x in ins.get(i, []): res.append(x)
    for x in ins.get(0, []): res.insert(0, x)
    return res

cases = []
def case(name, lines, phrase, what):
    cases.append((name, lines, phrase, what))

B = BASE
case("unknown_keyword", mk(B, ins={5: ["@@*FOO, BAR=1"]}), "unknown keyword *FOO", "a keyword parasol does not know")
case("unknown_parameter", mk(B, sub={1: "@@*NODE, NSET=ALL, COLOR=red"}), "unknown parameter COLOR for *NODE (accepted: NSET)", "a parameter *NODE does not take")
case("missing_type", mk(B, sub={6: "@@*ELEMENT, ELSET=SKIN"}), "*ELEMENT needs the parameter TYPE=", "required parameter missing")
case("unknown_element_type", mk(B, sub={6: "@@*ELEMENT, TYPE=C3D8, ELSET=SKIN"}), "element TYPE=C3D8 is unknown; use M3D3, M3D4, M3D6, M3D8, M3D9, T3D2 or MASS", "an element type outside the subset")
case("node_too_few_values", mk(B, sub={3: "@@2, 1"}), "*NODE data line has 2 values; expected 3 or 4: id, x, y[, z]", "node line with 2 values")
case("node_too_many_values", mk(B, sub={3: "@@2, 1, 0, 0, 5"}), "*NODE data line has 5 values; expected 3 or 4", "node line with 5 values")
case("node_not_a_number", mk(B, sub={3: "@@2, 1, abc, 0"}), "y 'abc' is not a number", "a word where a number belongs")
case("node_nan", mk(B, sub={3: "@@2, nan, 0, 0"}), "x is NaN; give a finite number", "NaN coordinate")
case("node_inf", mk(B, sub={3: "@@2, 1, inf, 0"}), "y 'inf' is infinite or overflows a double", "Inf coordinate")
case("node_double_overflow", mk(B, sub={3: "@@2, 1e999, 0, 0"}), "x '1e999' is infinite or overflows a double", "a number beyond double range")
case("node_id_beyond_64_bits", mk(B, sub={3: "@@99999999999999999999, 1, 0, 0"}), "node id '99999999999999999999' does not fit in 64 bits", "id beyond 64 bits")
case("node_id_zero", mk(B, sub={2: "@@0, 0, 0, 0"}), "node id 0 is out of range: ids start at 1", "id 0")
case("node_id_not_integer", mk(B, sub={2: "@@1.5, 0, 0, 0"}), "node id '1.5' is not an integer", "fractional id")
case("node_blank_field", mk(B, sub={3: "@@2, 1, , 0"}), "y is missing (empty field)", "blank field")
case("node_duplicate_id", mk(B, sub={4: "@@2, 1, 1, 0"}), "node 2 is defined twice (first at line 4)", "duplicated node id")
case("element_id_negative", mk(B, sub={7: "@@-5, 1, 2, 3, 4"}), "element id -5 is out of range: ids start at 1", "negative element id")
case("element_duplicate_id", mk(B, ins={7: ["@@1, 1, 2, 3, 4"]}), "element 1 is defined twice (first at line 8)", "duplicated element id")
case("element_undefined_node", mk(B, sub={7: "@@1, 1, 2, 3, 99"}), "element 1 refers to node 99, which no *NODE before this line defines", "reference to an undefined node")
case("element_node_beyond_64_bits", mk(B, sub={7: "@@1, 1, 2, 18446744073709551616, 4"}), "element 1 node 3 '18446744073709551616' does not fit in 64 bits", "node id beyond 64 bits in connectivity")
case("element_too_few_nodes", mk(B, sub={7: "@@1, 1, 2, 3"}), "element 1 of TYPE=M3D4 needs 4 nodes, got 3", "M3D4 with 3 nodes")
case("element_too_many_nodes", mk(B, sub={7: "@@1, 1, 2, 3, 4, 5"}, ins={5: ["5, 2, 2, 0"]}), "element 1 of TYPE=M3D4 has more than 4 nodes", "M3D4 with 5 nodes")
case("element_repeated_node", mk(B, sub={7: "@@1, 1, 2, 2, 4"}), "element 1 uses node 2 twice (positions 2 and 3)", "one node twice in an element")
case("element_zero_area", mk(B, sub={4: "3, 2, 0, 0", 5: "4, 3, 0, 0", 7: "@@1, 1, 2, 3, 4"}), "element 1 has zero area: its corner nodes are collinear", "collinear quad")
case("element_coincident_nodes", mk(B, sub={5: "4, 1, 1, 0", 7: "@@1, 1, 2, 3, 4"}), "element 1 is degenerate: nodes 3 and 4 are at the same point", "two nodes at one point")
case("cable_zero_length", mk(CABLE, sub={3: "2, 0, 0, 0", 5: "@@1, 1, 2"}), "element 1 has zero length: nodes 1 and 2 are at the same point", "zero-length cable")
M9 = mk(B, sub={6: "*ELEMENT, TYPE=M3D9, ELSET=SKIN", 7: "@@1, 1, 2, 3, 4,"}, ins={5: ["5, 0.5, 0, 0", "6, 1, 0.5, 0", "7, 0.5, 1, 0", "8, 0, 0.5, 0", "9, 0.5, 0.5, 0"]})
case("m3d9_continuation_missing", M9, "element 1 of TYPE=M3D9 needs 9 nodes, got 4: the line ends with ',' but no continuation line follows", "M3D9 line that promises a continuation")
case("m3d9_short_no_comma", mk(M9, sub={12: "@@1, 1, 2, 3, 4, 5, 6, 7, 8"}), "element 1 of TYPE=M3D9 needs 9 nodes, got 8 (end the line with ',' to continue it)", "M3D9 line short by one")
case("element_without_section", mk(B, ins={7: ["*ELEMENT, TYPE=T3D2, ELSET=WIRE", "@@2, 1, 3"]}), "element set 'WIRE' (1 T3D2 element from element 2) has no section: give it a *SOLID SECTION; gmsh writes each Physical Curve as T3D2 line elements", "element no section covers")
case("two_sections_one_element", mk(B, ins={14: ["@@*MEMBRANE SECTION, ELSET=SKIN, MATERIAL=CLOTH", "0.002"]}), "element 1 is already covered by the section at line 14; each element needs exactly one section", "two sections for one element")
case("solid_section_on_membrane", mk(B, sub={13: "@@*SOLID SECTION, ELSET=SKIN, MATERIAL=CLOTH"}), "*SOLID SECTION covers element 1 of type M3D4; use *MEMBRANE SECTION for it", "section kind does not fit the element")
case("membrane_section_on_cable", mk(CABLE, sub={9: "@@*MEMBRANE SECTION, ELSET=WIRE, MATERIAL=STEEL"}), "*MEMBRANE SECTION covers element 1 of type T3D2; use *SOLID SECTION for it", "membrane section on a cable")
case("mass_on_membrane", mk(B, sub={13: "@@*MASS, ELSET=SKIN"}), "*MASS covers element 1 of type M3D4", "*MASS on a membrane")
case("section_undefined_material", mk(B, sub={13: "@@*MEMBRANE SECTION, ELSET=SKIN, MATERIAL=STEEL"}), "*MEMBRANE SECTION refers to material 'STEEL', which no *MATERIAL defines", "section names an undefined material")
case("section_without_material", mk(B, sub={13: "@@*MEMBRANE SECTION, ELSET=SKIN"}), "*MEMBRANE SECTION needs the parameter MATERIAL=", "section without material")
case("section_undefined_elset", mk(B, sub={13: "@@*MEMBRANE SECTION, ELSET=CANOPY, MATERIAL=CLOTH"}), "*MEMBRANE SECTION refers to element set 'CANOPY', which no *ELSET or *ELEMENT, ELSET= defines", "section names an undefined elset")
case("material_without_elastic", mk(B, sub={13: "@@*MEMBRANE SECTION, ELSET=SKIN, MATERIAL=CLOTH"}, dele=(9, 10)), "material 'CLOTH' used by this *MEMBRANE SECTION has no *ELASTIC (E, nu)", "material lacks *ELASTIC")
case("elastic_outside_material", mk(B, ins={5: ["@@*ELASTIC", "1e6, 0.3"]}), "*ELASTIC is a material option: put it right after a *MATERIAL line", "material option outside a material")
case("elastic_twice", mk(B, ins={10: ["@@*ELASTIC", "2e6, 0.3"]}), "material 'CLOTH' has *ELASTIC twice", "two *ELASTIC in one material")
case("material_twice", mk(B, ins={12: ["@@*MATERIAL, NAME=cloth"]}), "material 'cloth' is defined twice", "duplicate material name")
case("material_data_line", mk(B, ins={8: ["@@1, 2"]}), "*MATERIAL takes no data lines", "data under *MATERIAL")
case("elastic_too_few_values", mk(B, sub={10: "@@1e6"}), "*ELASTIC data line has 1 value; expected 2: E, nu", "*ELASTIC without nu")
case("elastic_no_data_line", mk(B, sub={9: "@@*ELASTIC"}, dele=(10,)), "*ELASTIC needs exactly one data line (E, nu), found 0", "*ELASTIC with no data")
case("youngs_modulus_zero", mk(B, sub={10: "@@0, 0.3"}), "Young's modulus E = 0 must be > 0", "E = 0")
case("poisson_above_half", mk(B, sub={10: "@@1e6, 0.6"}), "Poisson's ratio nu = 0.6 must lie in (-1, 0.5]", "nu > 0.5")
case("poisson_minus_one", mk(B, sub={10: "@@1e6, -1"}), "Poisson's ratio nu = -1 must lie in (-1, 0.5]", "nu = -1")
case("density_negative", mk(B, sub={12: "@@-1"}), "density -1 must be >= 0", "rho < 0")
case("damping_negative", mk(B, ins={12: ["@@*DAMPING, ALPHA=-0.5"]}), "damping ALPHA=-0.5 must be >= 0", "negative damping")
case("damping_without_alpha", mk(B, ins={12: ["@@*DAMPING"]}), "*DAMPING needs ALPHA= (mass-proportional, 1/s) or BETA= (stiffness-proportional, s), or both", "damping without ALPHA or BETA")
case("damping_beta_negative", mk(B, ins={12: ["@@*DAMPING, ALPHA=0.5, BETA=-1e-4"]}), "damping BETA=-0.0001 must be >= 0", "negative stiffness-proportional damping")
case("thickness_zero", mk(B, sub={14: "@@0"}), "thickness 0 must be > 0", "t = 0")
case("area_negative", mk(CABLE, sub={10: "@@-1e-4"}), "cross-section area -0.0001 must be > 0", "area < 0")
case("mass_negative", mk(CABLE, ins={5: ["*ELEMENT, TYPE=MASS, ELSET=PAY", "2, 2", "*MASS, ELSET=PAY", "@@-2.5"]}), "mass -2.5 must be >= 0", "mass < 0")
case("time_increment_zero", mk(B, sub={19: "@@0, 1"}), "time increment 0 must be > 0", "dt = 0")
case("step_time_negative", mk(B, sub={19: "@@0.01, -1"}), "step time -1 must be > 0", "total time < 0")
case("increment_exceeds_step", mk(B, sub={19: "@@2, 1"}), "time increment 2 exceeds the step time 1", "dt > total")
case("alpha_below_minus_third", mk(B, sub={18: "@@*DYNAMIC, ALPHA=-0.5"}), "HHT ALPHA=-0.5 must lie in [-1/3, 0]", "alpha < -1/3")
case("alpha_positive", mk(B, sub={18: "@@*DYNAMIC, ALPHA=0.1"}), "HHT ALPHA=0.1 must lie in [-1/3, 0]", "alpha > 0")
case("dynamic_two_data_lines", mk(B, ins={19: ["@@0.01, 2"]}), "*DYNAMIC takes exactly one data line; this is a second one", "two *DYNAMIC data lines")
case("output_frequency_zero", mk(B, ins={19: ["@@*OUTPUT, FREQUENCY=0"]}), "FREQUENCY 0 is out of range 1..2147483647", "frequency < 1")
case("output_without_frequency", mk(B, ins={19: ["@@*OUTPUT"]}), "*OUTPUT needs FREQUENCY=n (every n increments) or TIME INTERVAL=x (every x of step time)", "*OUTPUT without FREQUENCY")
case("amplitude_not_increasing", mk(B, ins={14: ["*AMPLITUDE, NAME=GUST", "0, 0, 1, 1,", "@@0.5, 2"]}), "amplitude time 0.5 does not increase (the previous time is 1)", "amplitude times go back")
case("amplitude_odd_values", mk(B, ins={14: ["@@*AMPLITUDE, NAME=GUST", "0, 0, 1"]}), "amplitude 'GUST' ends with a time that has no value", "amplitude with an odd count")
case("amplitude_undefined", mk(B, sub={20: "@@*DLOAD, AMPLITUDE=GUST"}), "AMPLITUDE=GUST is not defined", "load names an undefined amplitude")
case("dof_zero", mk(B, sub={16: "@@1, 0, 3"}), "first dof 0 is out of range 1..3", "dof 0")
case("dof_four", mk(B, sub={16: "@@1, 1, 4"}), "last dof 4 is out of range 1..3", "dof 4")
case("dof_reversed", mk(B, sub={16: "@@1, 3, 1"}), "last dof 1 is below first dof 3", "last dof < first dof")
case("boundary_undefined_nset", mk(B, sub={16: "@@FIXED, 1, 3"}), "node set 'FIXED' is not defined", "BC on an undefined set")
case("boundary_undefined_node", mk(B, sub={16: "@@77, 1, 3"}), "node 77 is not defined: no *NODE before this line defines it", "BC on an undefined node")
case("boundary_no_data", mk(B, sub={15: "@@*BOUNDARY"}, dele=(16,)), "*BOUNDARY has no data lines", "*BOUNDARY with no data")
case("cload_too_few_values", mk(CABLE, sub={17: "@@2, 1"}), "*CLOAD data line has 2 values; expected 3: node or node set, dof, value", "*CLOAD without value")
case("cload_outside_step", mk(CABLE, ins={12: ["@@*CLOAD", "2, 1, 10"]}), "*CLOAD belongs inside a step", "load outside a step")
case("dload_undefined_elset", mk(B, sub={21: "@@CANOPY, P, 1"}), "element set 'CANOPY' is not defined", "DLOAD on an undefined elset")
case("dload_undefined_element", mk(B, sub={21: "@@9, P, 1"}), "element 9 is not defined: no *ELEMENT defines it", "DLOAD on an undefined element id")
case("dload_unknown_label", mk(B, sub={21: "@@SKIN, P2, 1"}), "unknown *DLOAD type 'P2'; use P, GRAV or DRAG", "DLOAD label not supported")
case("dload_pressure_on_cable", mk(CABLE, sub={16: "*DLOAD", 17: "@@WIRE, P, 1"}), "*DLOAD P on element 1 of type T3D2: pressure acts on membranes (M3D3, M3D4, M3D9) only", "pressure on a cable")
case("dload_drag_on_membrane", mk(B, sub={21: "@@SKIN, DRAG, 0.1"}), "*DLOAD DRAG on element 1 of type M3D4: drag acts on T3D2 cables only", "drag on a membrane")
case("dload_gravity_zero_direction", mk(B, sub={21: "@@SKIN, GRAV, 9.81, 0, 0, 0"}), "gravity direction (0, 0, 0) is zero", "gravity without direction")
case("ic_stress_on_cable", mk(CABLE, ins={10: ["*INITIAL CONDITIONS, TYPE=STRESS", "@@WIRE, 100"]}), "TYPE=STRESS applies to membranes only; element 1 is T3D2", "prestress on a cable")
case("ic_unknown_type", mk(B, ins={14: ["@@*INITIAL CONDITIONS, TYPE=TEMPERATURE", "1, 20"]}), "*INITIAL CONDITIONS TYPE=TEMPERATURE is unknown; use VELOCITY or STRESS", "initial condition type not supported")
case("no_nodes", ["*MATERIAL, NAME=CLOTH", "*ELASTIC", "1e6, 0.3", "*STEP", "*STATIC", "0.1, 1", "*END STEP"], "no_nodes.inp: the deck defines no nodes", "a deck without *NODE")
case("no_elements", B[:5] + B[16:], "no_elements.inp: the deck defines no elements", "nodes but no elements")
case("no_step", B[:16], "no_step.inp: the deck has no step", "a deck with no step")
case("end_step_without_step", mk(B, ins={16: ["@@*END STEP"]}), "*END STEP without a *STEP", "*END STEP without *STEP")
case("step_not_closed", mk(B, sub={17: "@@*STEP"}, dele=(22,)), "the step opened here is not closed: add *END STEP", "a step never closed")
case("step_without_procedure", mk(B, sub={22: "@@*END STEP"}, dele=(18, 19)), "the step opened at line 18 has no *DYNAMIC or *STATIC", "a step with no procedure")
case("two_procedures", mk(B, ins={19: ["@@*STATIC", "0.1, 1"]}), "the step opened at line 18 already has a *DYNAMIC; one procedure per step", "*DYNAMIC and *STATIC in one step")
case("nested_step", mk(B, ins={19: ["@@*STEP"]}), "*STEP inside the step opened at line 18: close that one with *END STEP first", "a step inside a step")
case("model_data_in_step", mk(B, ins={19: ["@@*NODE", "9, 5, 5, 5"]}), "*NODE is model data: it cannot appear inside a step (opened at line 18)", "model data inside a step")
case("model_data_after_step", mk(B, ins={22: ["@@*NSET, NSET=LATE", "1"]}), "*NSET is model data: put it before the first *STEP", "model data after the steps")
case("procedure_outside_step", mk(B, ins={16: ["@@*DYNAMIC", "0.01, 1"]}), "*DYNAMIC belongs inside a step", "a procedure outside any step")
case("empty_nset", mk(B, ins={7: ["@@*NSET, NSET=EMPTY"]}), "node set 'EMPTY' is empty; give at least one member", "a set with no members")
case("empty_elset_from_element", mk(B, ins={7: ["@@*ELEMENT, TYPE=T3D2, ELSET=WIRE"]}), "element set 'WIRE' is empty: this *ELEMENT block has no data lines", "an *ELEMENT block with no elements")
case("generate_matches_nothing", mk(B, ins={7: ["*NSET, NSET=FAR, GENERATE", "@@100, 200, 1"]}), "GENERATE range 100..200 step 1 matches no defined node", "a GENERATE range that references nothing")
case("generate_reversed", mk(B, ins={7: ["*NSET, NSET=G, GENERATE", "@@4, 1, 1"]}), "GENERATE last 1 is below first 4", "GENERATE last < first")
case("generate_step_zero", mk(B, ins={7: ["*ELSET, ELSET=G, GENERATE", "@@1, 1, 0"]}), "GENERATE step 0 is out of range: ids start at 1", "GENERATE step 0")
case("set_references_undefined_set", mk(B, ins={7: ["*NSET, NSET=A", "@@1, NOPE"]}), "node set 'NOPE' is not defined before this line", "a set that references an undefined set")
case("elset_undefined_element", mk(B, ins={7: ["*ELSET, ELSET=A", "@@42"]}), "element 42 is not defined: no *ELEMENT before this line defines it", "an elset naming an undefined element")
case("duplicate_parameter", mk(B, sub={1: "@@*NODE, NSET=A, nset=B"}), "parameter NSET is given twice", "one parameter twice")
case("flag_with_value", mk(B, ins={7: ["@@*NSET, NSET=G, GENERATE=YES", "1, 4, 1"]}), "parameter GENERATE of *NSET takes no value", "a flag given a value")
case("parameter_without_value", mk(B, sub={6: "@@*ELEMENT, TYPE, ELSET=SKIN"}), "parameter TYPE of *ELEMENT needs a value (TYPE=...)", "a parameter without value")
case("bad_set_name", mk(B, sub={6: "@@*ELEMENT, TYPE=M3D4, ELSET=../skin"}), "element set name '../skin' must start with a letter or '_'", "a set name that could escape a directory")
case("set_name_bad_character", mk(B, sub={1: "@@*NODE, NSET=all/nodes"}), "node set name 'all/nodes' contains '/'", "a set name with a slash")
case("solver_bad_preconditioner", mk(B, ins={19: ["@@*SOLVER, PRECONDITIONER=ILU"]}), "PRECONDITIONER=ILU is unknown; use JACOBI, BJACOBI, TWOLEVEL or AMG", "unknown preconditioner")
case("solver_bad_forcing", mk(B, ins={19: ["@@*SOLVER, FORCING=NEWTON"]}), "FORCING=NEWTON is unknown; use EW or FIXED", "unknown forcing")
case("solver_bad_predictor", mk(B, ins={19: ["@@*SOLVER, PREDICTOR=EULER"]}), "PREDICTOR=EULER is unknown; use NEWMARK or TAYLOR", "unknown predictor")
case("solver_bad_product", mk(B, ins={19: ["@@*SOLVER, PRODUCT=CSR"]}), "PRODUCT=CSR is unknown; use EBE or ASSEMBLED", "unknown operator product")
case("solver_bad_globalization", mk(B, ins={19: ["@@*SOLVER, GLOBALIZATION=TRUST"]}), "GLOBALIZATION=TRUST is unknown; use LM or BACKTRACK", "unknown Newton step control")
case("solver_bad_tangent", mk(B, ins={19: ["@@*SOLVER, TANGENT=SECANT"]}), "TANGENT=SECANT is unknown; use FRESH, KEPT or AUTO", "unknown Newton matrices choice")
case("solver_bad_mass", mk(B, ins={19: ["@@*SOLVER, MASS=HEAVY"]}), "MASS=HEAVY is unknown; use LUMPED or CONSISTENT", "unknown mass matrix choice")
case("solver_negative_tolerance", mk(B, ins={19: ["@@*SOLVER, NEWTON TOL=-1"]}), "NEWTON TOL -1 must be > 0", "negative tolerance")
case("solver_fractional_iterations", mk(B, ins={19: ["@@*SOLVER, MAX ITER=2.5"]}), "MAX ITER '2.5' is not an integer", "iterations not an integer")
case("solver_data_line", mk(B, ins={19: ["*SOLVER, RESTART=20", "@@20"]}), "*SOLVER takes no data lines", "data under *SOLVER")
case("node_print_variable", mk(B, ins={19: ["*NODE PRINT, NSET=ALL", "@@S"]}, sub={1: "*NODE, NSET=ALL"}), "*NODE PRINT variable 'S' is not supported; use U (displacement) and RF (reaction force)", "history of an unsupported variable")
case("node_print_undefined_nset", mk(B, ins={19: ["@@*NODE PRINT, NSET=TIP", "U"]}), "NSET=TIP is not defined", "history of an undefined set")
case("nlgeom_no", mk(B, sub={17: "@@*STEP, NLGEOM=NO"}), "NLGEOM=NO: parasol is always geometrically nonlinear", "NLGEOM=NO")
case("data_before_keyword", ["@@1, 0, 0, 0"] + B, "data line before any keyword", "data before any keyword")
case("star_without_keyword", mk(B, ins={5: ["@@*"]}), "a '*' with no keyword name", "a lone star")
case("truncated_mid_line", B[:2] + ["@@2, 1"], "*NODE data line has 2 values; expected 3 or 4", "file cut in a node line (no newline at the end)")
case("truncated_mid_step", mk(B[:19], sub={17: "@@*STEP"}), "the step opened here is not closed: add *END STEP", "file cut inside the step")
case("comments_only", ["** nothing but comments", "**"], "comments_only.inp: the deck is empty: no keyword lines", "comments only")
# automatic increments and time-interval output (*DYNAMIC/*STATIC data line, ERROR TOL, TIME INTERVAL)
case("increment_min_zero", mk(B, sub={19: "@@0.01, 1, 0"}), "minimum increment 0 must be > 0", "dt_min = 0")
case("increment_min_above_initial", mk(B, sub={19: "@@0.01, 1, 0.02"}), "minimum increment 0.02 exceeds the initial increment 0.01", "dt_min > dt")
case("increment_max_below_initial", mk(B, sub={19: "@@0.01, 1, 1e-5, 0.001"}), "maximum increment 0.001 is below the initial increment 0.01", "dt_max < dt")
case("increment_five_fields", mk(B, sub={19: "@@0.01, 1, 1e-5, 0.1, 2"}), "*DYNAMIC data line has 5 values; expected 2 to 4: initial increment, step time[, minimum increment[, maximum increment]]", "five fields")
case("direct_with_bounds", mk(B, sub={18: "*DYNAMIC, DIRECT", 19: "@@0.01, 1, 1e-5"}), "*DYNAMIC data line has 3 values; expected 2 with DIRECT: time increment, step time", "DIRECT and bounds")
case("error_tol_zero", mk(B, sub={18: "@@*DYNAMIC, ERROR TOL=0"}), "ERROR TOL=0 must lie in (0, 1] (the local error per increment, relative)", "ERROR TOL = 0")
case("error_tol_with_direct", mk(B, sub={18: "@@*DYNAMIC, DIRECT, ERROR TOL=0.01"}), "ERROR TOL sets the accuracy of automatic increments; DIRECT fixes them: give one or the other", "ERROR TOL with DIRECT")
case("newton_target_zero", mk(B, sub={18: "@@*DYNAMIC, NEWTON TARGET=0"}), "NEWTON TARGET 0 is out of range 1..1000", "NEWTON TARGET = 0")
case("newton_target_with_direct", mk(B, sub={18: "@@*DYNAMIC, DIRECT, NEWTON TARGET=4"}), "NEWTON TARGET steers automatic increments; DIRECT fixes them: give one or the other", "NEWTON TARGET with DIRECT")
case("output_frequency_and_interval", mk(B, ins={19: ["@@*OUTPUT, FREQUENCY=2, TIME INTERVAL=0.1"]}), "*OUTPUT takes FREQUENCY= or TIME INTERVAL=, not both", "both output controls")
case("node_print_interval_negative", mk(B, ins={19: ["@@*NODE PRINT, NSET=ALL, TIME INTERVAL=-1", "U"]}, sub={1: "*NODE, NSET=ALL"}), "TIME INTERVAL=-1 must be > 0", "negative print interval")
case("node_print_variable_twice", mk(B, ins={19: ["*NODE PRINT, NSET=ALL", "@@U, RF, u"]}, sub={1: "*NODE, NSET=ALL"}), "*NODE PRINT variable u is listed twice", "U twice")

# decks of other tools (gmsh's and CalculiX's names and keywords), *INCLUDE, many errors
case("element_cps6", mk(B, sub={6: "*ELEMENT, TYPE=CPS6, ELSET=SKIN", 7: "@@1, 1, 2, 3, 4"}), "element 1 of TYPE=M3D6 needs 6 nodes, got 4", "gmsh's second-order triangle (read as M3D6) with a quadrilateral's 4 nodes")
case("element_t3d3", mk(B, ins={7: ["@@*ELEMENT, TYPE=T3D3, ELSET=EDGE", "2, 1, 2, 3"]}), "element TYPE=T3D3: 3-node line elements have no parasol element; gmsh writes each Physical Curve of a second-order mesh as T3D3", "gmsh's second-order Physical Curve")
case("element_cps8", mk(B, sub={6: "*ELEMENT, TYPE=CPS8, ELSET=SKIN", 7: "@@1, 1, 2, 3, 4"}), "element 1 of TYPE=M3D8 needs 8 nodes, got 4", "gmsh's 8-node quadrilateral (read as M3D8) with 4 nodes")
case("elastic_orthotropic", mk(B, sub={9: "@@*ELASTIC, TYPE=ORTHOTROPIC"}), "*ELASTIC, TYPE=ORTHOTROPIC is not supported: parasol's materials are isotropic (TYPE=ISOTROPIC, the default)", "an orthotropic material")
case("step_inc_zero", mk(B, sub={17: "@@*STEP, INC=0"}), "INC 0 is out of range 1..2147483647", "*STEP, INC=0")
case("node_file_variable", mk(B, ins={21: ["*NODE FILE", "@@U, PEEQ"]}), "*NODE FILE variable 'PEEQ' is not written by parasol; use U, V or RF (frames: docs/OUTPUT.md)", "a CalculiX nodal variable parasol does not write")
case("el_file_variable", mk(B, ins={21: ["*EL FILE, FREQUENCY=2", "@@S, ENER"]}), "*EL FILE variable 'ENER' is not written by parasol; use S or E", "a CalculiX element variable parasol does not write")
case("node_file_output", mk(B, ins={21: ["@@*NODE FILE, OUTPUT=4D", "U"]}), "OUTPUT=4D is unknown; use 2D or 3D", "*NODE FILE, OUTPUT= neither 2D nor 3D")
case("node_file_frequency_zero", mk(B, ins={21: ["@@*NODE FILE, FREQUENCY=0", "U"]}), "FREQUENCY 0 is out of range 1..2147483647", "*NODE FILE, FREQUENCY=0")
case("include_no_input", mk(B, ins={5: ["@@*INCLUDE"]}), "*INCLUDE needs the parameter INPUT=", "*INCLUDE without INPUT=")
case("include_missing", mk(B, ins={5: ["@@*INCLUDE, INPUT=include/nowhere.inp"]}), "*INCLUDE, INPUT=include/nowhere.inp: tests/decks/bad/include/nowhere.inp: cannot open the deck: No such file or directory", "*INCLUDE of a file that does not exist")
case("include_not_a_file", mk(B, ins={5: ["@@*INCLUDE, INPUT=/dev/null"]}), "*INCLUDE, INPUT=/dev/null: /dev/null is not a regular file", "*INCLUDE of a device")
# the nodes in a file of their own (include/nodes.inp): an error after it names the main deck's line,
# one inside it the included file's, one that refers across files names the other file
NODES = "\n".join(B[1:5]) + "\n"
INC = mk(B, dele=(2, 3, 4, 5), ins={1: ["*INCLUDE, INPUT=include/nodes.inp"]})
case("include_then_error", mk(INC, sub={4: "@@1, 1, 2, 3, 99"}), "element 1 refers to node 99, which no *NODE before this line defines", "an error in the deck after an *INCLUDE (its line in the deck)")
case("include_duplicate_node", mk(INC, ins={2: ["@@3, 5, 5, 0"]}), "node 3 is defined twice (first at tests/decks/bad/include/nodes.inp:3); node ids must be unique", "a node defined in the deck and in its *INCLUDE")
includes = [("include/nodes.inp", NODES),
            ("include/nodes_bad.inp", NODES.replace("2, 1, 0, 0", "2, 1, abc, 0")),
            ("include/self.inp", "** includes itself\n*INCLUDE, INPUT=self.inp\n"),
            ("include/nested.inp", "** includes the nodes from the folder above\n*INCLUDE, INPUT=../include/nodes_bad.inp\n")]
# (name, deck lines, the whole expected text: several lines where the reader goes on)
multi = []
multi.append(("include_bad_line", mk(B, dele=(2, 3, 4, 5), ins={1: ["*INCLUDE, INPUT=include/nodes_bad.inp"]}),
              "include/nodes_bad.inp:2: y 'abc' is not a number", "an error inside an *INCLUDE file (its file and line)"))
multi.append(("include_nested", mk(B, dele=(2, 3, 4, 5), ins={1: ["*INCLUDE, INPUT=include/nested.inp"]}),
              "include/../include/nodes_bad.inp:2: y 'abc' is not a number", "an error two *INCLUDE levels down"))
multi.append(("include_self", mk(B, ins={5: ["*INCLUDE, INPUT=include/self.inp"]}),
              "include/self.inp:2: *INCLUDE of tests/decks/bad/include/self.inp is nested more than 16 files deep (does a file include itself?)",
              "a file that includes itself"))
multi.append(("three_errors", mk(B, sub={10: "1e6, 0.7", 12: "-1", 14: "0"}),
              "three_errors.inp:11: Poisson's ratio nu = 0.7 must lie in (-1, 0.5]\n"
              "tests/decks/bad/three_errors.inp:13: density -1 must be >= 0\n"
              "tests/decks/bad/three_errors.inp:15: thickness 0 must be > 0", "three errors in the model data: all three reported"))
multi.append(("many_errors", mk(B, ins={5: ["n%d, 0, 0, 0" % k for k in range(1, 26)]}),
              "many_errors.inp:26: node id 'n20' is not an integer\n"
              "tests/decks/bad/many_errors.inp: stopped after 20 errors", "25 bad node lines: 20 reported, then the reader stops"))

# raw-byte cases
raw = []
raw.append(("empty_file", b"", "empty_file.inp: the deck is empty: no keyword lines", "a 0-byte file"))
import random
random.seed(8)
garbage = bytes(random.randrange(256) for _ in range(4096))
garbage = b"\x7fELF\x02\x01\x01\x00" + garbage
raw.append(("binary_garbage", garbage, "binary_garbage.inp:1: byte 0x7f at column 1: a deck is plain text", "binary garbage (an ELF-like header)"))
nul = ("\n".join(B)).replace("2, 1, 0, 0", "2, 1, 0\x00, 0").encode()
raw.append(("nul_byte", nul, "nul_byte.inp:3: byte 0x00 at column 8", "a NUL byte inside a node line"))
long = ("\n".join(B[:2]) + "\n** " + "x" * 99997 + "\n" + "\n".join(B[2:]) + "\n").encode()
raw.append(("long_line", long, "long_line.inp:3: line is 100000 characters long; the limit is 65536", "a 100000-character line"))
longnum = ("\n".join(B[:2]) + "\n2, 1" + "0" * 70000 + ", 0, 0\n" + "\n".join(B[3:]) + "\n").encode()
raw.append(("long_number_line", longnum, "long_number_line.inp:3: line is 70010 characters long", "a 70000-digit number"))
crlf_bad = ("\r\n".join(mk(B, sub={3: "2, 1, 0, zero"})) + "\r\n").encode()
raw.append(("crlf_not_a_number", crlf_bad, "crlf_not_a_number.inp:3: z 'zero' is not a number", "CRLF deck with a word as a coordinate (the CR must not leak into the message)"))

os.makedirs(out, exist_ok=True)
for name, lines, phrase, what in cases:
    body = []
    exp_line = None
    for i, l in enumerate(lines, 2):  # line 1 is the header comment
        if l.startswith("@@"):
            exp_line = i; l = l[2:]
        body.append(l)
    text = "** bad deck: " + what + "\n" + "\n".join(body)
    if name != "truncated_mid_line": text += "\n"
    open(os.path.join(out, name + ".inp"), "w").write(text)
    if exp_line is not None: exp = "%s.inp:%d: %s" % (name, exp_line, phrase)
    else: exp = phrase if phrase.startswith(name + ".inp") else "%s.inp: %s" % (name, phrase)
    open(os.path.join(out, name + ".expect"), "w").write(exp + "\n")
for name, lines, phrase, what in multi:
    open(os.path.join(out, name + ".inp"), "w").write("** bad deck: " + what + "\n" + "\n".join(lines) + "\n")
    open(os.path.join(out, name + ".expect"), "w").write(phrase + "\n")
for path, text in includes:
    os.makedirs(os.path.dirname(os.path.join(out, path)), exist_ok=True)
    open(os.path.join(out, path), "w").write(text)
for name, data, phrase, what in raw:
    open(os.path.join(out, name + ".inp"), "wb").write(data)
    open(os.path.join(out, name + ".expect"), "w").write(phrase + "\n")
print(len(cases) + len(multi) + len(raw), "decks")
