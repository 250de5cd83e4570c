#include "parameters.h"

#include "point_list.h"

#include <stdexcept>

namespace fe2dem::fem
{
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::Selection;

  namespace
  {
    const Double positive(1e-300);
    const Double non_negative(0.0);
  } // namespace

  void MeshParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh");
    prm.declare_entry(
        "Type", "bar",
        Selection("bar|notched bar|notched beam|plate with hole|quarter annulus|gmsh"),
        "Geometry. bar: box [0,L]x[0,W]x[0,T]; notched bar: the bar with two "
        "opposite notches of the given depth and width at x = L/2 (cut from y = 0 "
        "and y = W); both number their faces x=0: 0, x=L: 1, y=0: 2, y=W: 3, z=0: 4, "
        "z=T: 5, notch faces: 6. notched beam: the bar with one notch, cut from "
        "y = 0, for three-point bending; its faces as the bar's, except the load "
        "patch, the top faces within Load width of x = L/2 (9). "
        "plate with hole: [0,L]x[0,W] (x T in 3D) with a "
        "central hole (deal.II plate_with_a_hole ids: x: 0/1, y: 2/3, hole: 4, "
        "z: 5/6). quarter annulus (2D): inner radius 0, outer 1, x=0 edge 2, y=0 "
        "edge 3. gmsh: read 'File' (physical tags become boundary ids).");
    prm.declare_entry("File", "", dealii::Patterns::Anything(), "Gmsh .msh file for Type = gmsh.");
    prm.declare_entry("Length", "1", positive, "L: extent in x.");
    prm.declare_entry("Width", "0.2", positive, "W: extent in y.");
    prm.declare_entry("Thickness", "0.1", positive, "T: extent in z (3D only).");
    prm.declare_entry("Coarse cell size", "0.1", positive,
                      "Edge length of the coarse cells of bar, notched bar and notched beam (L, W, "
                      "T and the notch must be multiples of it for the notched ones).");
    prm.declare_entry("Notch depth", "0.05", positive,
                      "Depth of each notch (notched bar, notched beam).");
    prm.declare_entry("Notch width", "0.1", positive,
                      "Width of the notches in x (notched bar, notched beam).");
    prm.declare_entry("Load width", "0.1", positive,
                      "Width of the load patch centred on the top face (notched beam): the top "
                      "faces whose centres lie within it (one cell wide keeps the crack straight: "
                      "a wider rigid patch splits it towards its corners, docs/fem.md).");
    prm.declare_entry("Hole radius", "0.05", positive,
                      "Radius of the hole (plate with hole), < W/2.");
    prm.declare_entry("Inner radius", "0.5", positive, "Inner radius (quarter annulus).");
    prm.declare_entry("Outer radius", "1", positive, "Outer radius (quarter annulus).");
    prm.declare_entry("Global refinements", "0", Integer(0, 12),
                      "Number of uniform refinements of the coarse mesh.");
    prm.declare_entry("Random distortion", "0", Double(0.0, 0.4),
                      "Move interior coarse vertices randomly by this fraction of the local cell "
                      "size (tests on distorted meshes); 0 keeps the mesh regular.");
    prm.leave_subsection();
  }

  void MeshParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh");
    type = prm.get("Type");
    file = prm.get("File");
    length = prm.get_double("Length");
    width = prm.get_double("Width");
    thickness = prm.get_double("Thickness");
    coarse_cell_size = prm.get_double("Coarse cell size");
    notch_depth = prm.get_double("Notch depth");
    notch_width = prm.get_double("Notch width");
    load_width = prm.get_double("Load width");
    hole_radius = prm.get_double("Hole radius");
    inner_radius = prm.get_double("Inner radius");
    outer_radius = prm.get_double("Outer radius");
    refinements = prm.get_integer("Global refinements");
    distortion = prm.get_double("Random distortion");
    prm.leave_subsection();
  }

  void BoundaryParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Boundary conditions");
    prm.declare_entry("Displacement", "", dealii::Patterns::Anything(),
                      "Prescribed displacements, ';'-separated entries 'boundary id: components: "
                      "programme', e.g. '0: xyz: 0; 1: x: 0 0, 1 1e-3' (components among x, y, z; "
                      "programme: a number or a piecewise-linear table 't0 v0, t1 v1, ...').");
    prm.declare_entry("Symmetry", "", dealii::Patterns::Anything(),
                      "Symmetry planes (zero normal displacement), entries 'boundary id: normal "
                      "component', e.g. '2: y; 4: z'. The plane must be normal to that axis.");
    prm.declare_entry("Traction", "", dealii::Patterns::Anything(),
                      "Tractions (force per area), entries 'boundary id: direction vector: "
                      "programme', e.g. '1: 1 0: 0 0, 1 1e6' (traction = direction * programme).");
    prm.declare_entry("Pressure", "", dealii::Patterns::Anything(),
                      "Pressures (traction -p n, positive pushes into the body), entries "
                      "'boundary id: programme', e.g. '0: 0 0, 1 1e6'.");
    prm.leave_subsection();
  }

  void BoundaryParameters::parse(ParameterHandler &prm, const unsigned int dim)
  {
    prm.enter_subsection("Boundary conditions");
    const std::string section = "Boundary conditions/";
    conditions.displacement =
        parse_displacement_conditions(prm.get("Displacement"), section + "Displacement");
    for (auto &c : parse_symmetry_conditions(prm.get("Symmetry"), section + "Symmetry"))
      conditions.displacement.push_back(c);
    conditions.traction = parse_traction_conditions(prm.get("Traction"), dim, section + "Traction");
    conditions.pressure = parse_pressure_conditions(prm.get("Pressure"), section + "Pressure");
    for (const auto &c : conditions.displacement)
      if (dim == 2 && c.components[2])
        throw std::runtime_error(section + "Displacement/Symmetry: component z on boundary " +
                                 std::to_string(c.boundary_id) + " does not exist in 2D");
    prm.leave_subsection();
  }

  void MaterialParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Material");
    std::string names;
    for (const MaterialModel &m : material_models())
      names += "\n  " + m.name + ": " + m.description;
    prm.declare_entry("Model", "elastic", dealii::Patterns::Anything(),
                      "Constitutive model of every material point, one of:" + names);
    prm.declare_entry("Young's modulus", "1e9", positive,
                      "E (stress units) of the continuum models (elastic, damage).");
    prm.declare_entry("Poisson's ratio", "0.25", Double(-0.99, 0.49),
                      "nu of the continuum models (2D: plane strain).");
    for (const MaterialModel &m : material_models())
      m.declare(prm);
    prm.leave_subsection();
  }

  void MaterialParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Material");
    model = prm.get("Model");
    try
    {
      factory = material_model(model).parse(prm);
    }
    catch (...)
    {
      prm.leave_subsection();
      throw;
    }
    prm.leave_subsection();
  }

  void LoadSteppingParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Load stepping");
    prm.declare_entry("End time", "1", positive, "Pseudo-time at which the job ends.");
    prm.declare_entry("Initial step", "0.1", positive, "First load step.");
    prm.declare_entry("Minimum step", "1e-4", positive,
                      "The run stops (saving the last converged state) when a step this small "
                      "still fails.");
    prm.declare_entry("Maximum step", "0.1", positive, "Largest load step.");
    prm.declare_entry("Growth factor", "1.5", Double(1.0, 10.0),
                      "Step growth after an easy step (at most 'Easy iterations' iterations).");
    prm.declare_entry("Cut factor", "0.5", Double(0.01, 0.99), "Step reduction after a failure.");
    prm.declare_entry("Easy iterations", "4", Integer(1, 1000),
                      "A step converging in at most this many iterations is easy.");
    prm.leave_subsection();
  }

  void LoadSteppingParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Load stepping");
    end_time = prm.get_double("End time");
    initial_step = prm.get_double("Initial step");
    min_step = prm.get_double("Minimum step");
    max_step = prm.get_double("Maximum step");
    growth_factor = prm.get_double("Growth factor");
    cut_factor = prm.get_double("Cut factor");
    easy_iterations = prm.get_integer("Easy iterations");
    prm.leave_subsection();
    if (!(min_step <= initial_step && initial_step <= max_step))
      throw std::runtime_error("Load stepping: need Minimum step <= Initial step <= Maximum step");
  }

  void PathFollowingParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Path following");
    prm.declare_entry(
        "Control", "none", Selection("none|opening"),
        "none: the displacement programmes are followed in pseudo-time (displacement control; "
        "a softening structure that snaps back stops the run). opening: indirect displacement "
        "control, which follows softening and snap-back: a load factor lambda scales the "
        "displacement programmes (each must be linear: a constant or a table without kinks, "
        "read as its line at time lambda), and each step finds lambda so that the opening "
        "reaches its programme's value at the step's pseudo-time. Tractions and pressures "
        "follow the pseudo-time, not lambda (e.g. a constant confinement). curve.csv gains the "
        "columns load_factor and opening.");
    prm.declare_entry("Opening points", "", dealii::Patterns::Anything(),
                      "Two points 'x1, y1[, z1]; x2, y2[, z2]': the opening is the displacement "
                      "component of the mesh node nearest the second minus that of the node "
                      "nearest the first, e.g. the two lips of a notch (a crack-mouth opening).");
    prm.declare_entry("Opening component", "x", Selection("x|y|z"),
                      "The displacement component of the opening.");
    prm.declare_entry("Opening", "0", dealii::Patterns::Anything(),
                      "The opening as a programme of pseudo-time, 't0 v0, t1 v1, ...' (it may "
                      "fall again: unloading). It must grow monotonically through softening, as "
                      "an opening across the crack does.");
    prm.leave_subsection();
  }

  void PathFollowingParameters::parse(ParameterHandler &prm, const unsigned int dim)
  {
    prm.enter_subsection("Path following");
    control = prm.get("Control");
    const std::string text = prm.get("Opening points");
    component = std::string("xyz").find(prm.get("Opening component"));
    opening = LoadProgramme::parse(prm.get("Opening"), "Path following/Opening");
    prm.leave_subsection();
    points.clear();
    if (!active())
      return;
    points = parse_point_list(text, 2, dim, "Path following/Opening points");
    if (component >= dim)
      throw std::runtime_error("Path following/Opening component: z in a 2D job");
  }

  void NewtonParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Newton");
    prm.declare_entry("Maximum iterations", "25", Integer(1, 10000),
                      "Iterations before the load step is cut.");
    prm.declare_entry("Residual tolerance", "1e-8", positive,
                      "Converged when |residual| <= this * |internal force| (free dofs; the force "
                      "scale is the largest seen so far) ...");
    prm.declare_entry(
        "Increment tolerance", "1e-8", positive,
        "... and |Newton correction| <= this * max(|displacement increment of the step|, "
        "|displacement|).");
    prm.declare_entry("Line search", "true", Bool(),
                      "Backtracking line search on the residual norm (needed with approximate "
                      "tangents and softening).");
    prm.declare_entry("Maximum line search steps", "6", Integer(1, 50),
                      "Halvings of the step length before the last one is taken anyway.");
    prm.declare_entry("Stagnation iterations", "0", Integer(0, 10000),
                      "Give up on a step (the load step is cut) once its residual has not "
                      "halved over this many iterations, instead of spending Maximum "
                      "iterations on a residual that no longer falls (e.g. DEM RVEs whose "
                      "response is rough at the iterates' distance); 0: off.");
    prm.leave_subsection();
  }

  void NewtonParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Newton");
    max_iterations = prm.get_integer("Maximum iterations");
    residual_tolerance = prm.get_double("Residual tolerance");
    increment_tolerance = prm.get_double("Increment tolerance");
    line_search = prm.get_bool("Line search");
    max_line_search = prm.get_integer("Maximum line search steps");
    stagnation_iterations = prm.get_integer("Stagnation iterations");
    prm.leave_subsection();
  }

  void LinearSolverParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Linear solver");
    prm.declare_entry("Type", "CG", Selection("CG|GMRES|direct"),
                      "CG (symmetric tangents) or GMRES, both distributed, with Trilinos ML "
                      "AMG: for large meshes; their round-off depends on the number of ranks. "
                      "direct: rank 0 sums the cells' contributions in the order of their ids "
                      "and solves with UMFPACK, so that results are the same to the last bit "
                      "on any number of ranks; for meshes up to some 10^5 dofs (FE2's).");
    prm.declare_entry("Relative tolerance", "1e-10", positive, "Relative residual of the solve.");
    prm.declare_entry("Maximum iterations", "2000", Integer(1, 1000000), "Krylov iterations.");
    prm.leave_subsection();
  }

  void LinearSolverParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Linear solver");
    type = prm.get("Type");
    relative_tolerance = prm.get_double("Relative tolerance");
    max_iterations = prm.get_integer("Maximum iterations");
    prm.leave_subsection();
  }

  void OutputParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    prm.declare_entry("Directory", "output", dealii::Patterns::Anything(),
                      "Where solution.pvd, the VTU files, curve.csv and the checkpoint go.");
    prm.declare_entry("VTU interval", "1", Integer(0, 100000),
                      "Write fields every this many converged steps (and at the end); 0: never.");
    prm.declare_entry("Checkpoint interval", "0", Integer(0, 100000),
                      "Checkpoint every this many steps; 0: only at the end or when the run "
                      "stops early.");
    prm.declare_entry("Restart from", "", dealii::Patterns::Anything(),
                      "A checkpoint directory (e.g. output/checkpoint) to continue from; empty: "
                      "start at time 0. The mesh and boundary parameters must be the same.");
    prm.leave_subsection();
  }

  void OutputParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    directory = prm.get("Directory");
    vtu_interval = prm.get_integer("VTU interval");
    checkpoint_interval = prm.get_integer("Checkpoint interval");
    restart_from = prm.get("Restart from");
    prm.leave_subsection();
  }

  void Parameters::declare(ParameterHandler &prm)
  {
    prm.declare_entry("Dimension", "2", Integer(2, 3), "2 (plane strain) or 3.");
    prm.declare_entry("Polynomial degree", "1", Integer(1, 2), "1: Q1 elements, 2: Q2 elements.");
    MeshParameters::declare(prm);
    BoundaryParameters::declare(prm);
    MaterialParameters::declare(prm);
    LoadSteppingParameters::declare(prm);
    PathFollowingParameters::declare(prm);
    NewtonParameters::declare(prm);
    LinearSolverParameters::declare(prm);
    OutputParameters::declare(prm);
  }

  void Parameters::parse(ParameterHandler &prm)
  {
    dimension = prm.get_integer("Dimension");
    degree = prm.get_integer("Polynomial degree");
    mesh.parse(prm);
    boundary.parse(prm, dimension);
    material.parse(prm);
    stepping.parse(prm);
    path_following.parse(prm, dimension);
    newton.parse(prm);
    linear_solver.parse(prm);
    output.parse(prm);
    if (path_following.active())
    {
      bool scaled = false;
      for (const auto &c : boundary.conditions.displacement)
      {
        if (!c.programme.is_affine())
          throw std::runtime_error(
              "Boundary conditions/Displacement of boundary " + std::to_string(c.boundary_id) +
              ": under Path following/Control = opening every displacement programme must be "
              "linear (a constant or 't0 v0, t1 v1'): the load factor scales it; load and unload "
              "through the Path following/Opening programme instead");
        scaled = scaled || c.programme.slope() != 0.0;
      }
      if (!scaled)
        throw std::runtime_error(
            "Path following/Control = opening: no displacement programme changes with the load "
            "factor; give the loaded boundary a programme such as '1: x: 0 0, 1 1e-3'");
    }
  }

  Parameters parameters_from_string(const std::string &prm_text)
  {
    ParameterHandler prm;
    Parameters::declare(prm);
    prm.parse_input_from_string(prm_text);
    Parameters p;
    p.parse(prm);
    return p;
  }
} // namespace fe2dem::fem
