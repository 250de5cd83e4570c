#pragma once
// The parameters of a macro job: one struct per .prm section, each with declare() (names,
// defaults, ranges and documentation) and parse() (read back into plain values).
#include "loads.h"
#include "materials/registry.h"

#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <string>
#include <vector>

namespace fe2dem::fem
{
  using dealii::ParameterHandler;

  struct MeshParameters
  {
    std::string type =
        "bar"; // bar | notched bar | notched beam | plate with hole | quarter annulus | gmsh
    std::string file;
    double length = 1.0, width = 0.2, thickness = 0.1;
    double coarse_cell_size = 0.1;
    double notch_depth = 0.05, notch_width = 0.1;
    double load_width = 0.1;
    double hole_radius = 0.05;
    double inner_radius = 0.5, outer_radius = 1.0;
    unsigned int refinements = 0;
    double distortion = 0.0;

    static void declare(ParameterHandler &prm);
    void parse(ParameterHandler &prm);
  };

  struct BoundaryParameters
  {
    BoundaryConditions conditions;

    static void declare(ParameterHandler &prm);
    void parse(ParameterHandler &prm, unsigned int dim);
  };

  /// Material/Model and the parsed parameters of that model (materials/registry.h).
  struct MaterialParameters
  {
    std::string model = "elastic";
    std::shared_ptr<const MaterialFactory> factory;

    static void declare(ParameterHandler &prm);
    void parse(ParameterHandler &prm);
  };

  struct LoadSteppingParameters
  {
    double end_time = 1.0, initial_step = 0.1, min_step = 1e-4, max_step = 0.1;
    double growth_factor = 1.5, cut_factor = 0.5;
    unsigned int easy_iterations = 4;

    static void declare(ParameterHandler &prm);
    void parse(ParameterHandler &prm);
  };

  /// Path following (indirect displacement control): the load factor lambda scales the
  /// displacement programmes (u = programme line at lambda) and is found in each step so that an
  /// opening, the difference of one displacement component between the mesh nodes nearest two
  /// points, reaches its programme's value at the step's pseudo-time. Follows softening and
  /// snap-back, where the load and the end displacement fall while the opening grows.
  struct PathFollowingParameters
  {
    std::string control = "none";            // none | opening
    std::vector<std::vector<double>> points; // two points, dim coordinates each
    unsigned int component = 0;              // x: 0, y: 1, z: 2
    LoadProgramme opening;

    bool active() const { return control != "none"; }
    static void declare(ParameterHandler &prm);
    void parse(ParameterHandler &prm, unsigned int dim);
  };

  struct NewtonParameters
  {
    unsigned int max_iterations = 25;
    double residual_tolerance = 1e-8;
    double increment_tolerance = 1e-8;
    bool line_search = true;
    unsigned int max_line_search = 6;
    /// Give up on a step (and cut it) once its residual has not halved over this many
    /// iterations; 0: only max_iterations gives up.
    unsigned int stagnation_iterations = 0;

    static void declare(ParameterHandler &prm);
    void parse(ParameterHandler &prm);
  };

  struct LinearSolverParameters
  {
    std::string type = "CG"; // CG | GMRES | direct
    double relative_tolerance = 1e-10;
    unsigned int max_iterations = 2000;

    static void declare(ParameterHandler &prm);
    void parse(ParameterHandler &prm);
  };

  struct OutputParameters
  {
    std::string directory = "output";
    unsigned int vtu_interval = 1;        // 0: no VTU output
    unsigned int checkpoint_interval = 0; // 0: only at the end and when the run stops early
    std::string restart_from;

    static void declare(ParameterHandler &prm);
    void parse(ParameterHandler &prm);
  };

  struct Parameters
  {
    unsigned int dimension = 2;
    unsigned int degree = 1;
    MeshParameters mesh;
    BoundaryParameters boundary;
    MaterialParameters material;
    LoadSteppingParameters stepping;
    PathFollowingParameters path_following;
    NewtonParameters newton;
    LinearSolverParameters linear_solver;
    OutputParameters output;

    static void declare(ParameterHandler &prm);
    void parse(ParameterHandler &prm);
  };

  /// Convenience for tests and tools: declare, read @p prm_text (.prm syntax), parse.
  Parameters parameters_from_string(const std::string &prm_text);
} // namespace fe2dem::fem
