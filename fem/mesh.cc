#include "mesh.h"

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>

#include <cmath>
#include <fstream>
#include <set>
#include <stdexcept>

namespace fe2dem::fem
{
  using namespace dealii;

  namespace
  {
    /// Number of coarse cells of size h along a length, requiring an exact fit.
    unsigned int cells_along(const double length, const double h, const std::string &what)
    {
      const long n = std::lround(length / h);
      if (n < 1 || std::abs(n * h - length) > 1e-9 * length)
        throw std::runtime_error("Mesh/" + what + " (" + std::to_string(length) +
                                 ") must be a positive multiple of Mesh/Coarse cell size (" +
                                 std::to_string(h) + ")");
      return static_cast<unsigned int>(n);
    }

    template <int dim>
    Point<dim> box_corner(const MeshParameters &p)
    {
      Point<dim> c;
      c[0] = p.length;
      c[1] = p.width;
      if (dim == 3)
        c[dim - 1] = p.thickness;
      return c;
    }

    template <int dim>
    std::vector<unsigned int> box_cells(const MeshParameters &p)
    {
      std::vector<unsigned int> n = {cells_along(p.length, p.coarse_cell_size, "Length"),
                                     cells_along(p.width, p.coarse_cell_size, "Width")};
      if (dim == 3)
        n.push_back(cells_along(p.thickness, p.coarse_cell_size, "Thickness"));
      return n;
    }

    /// Bar faces: x=0: 0, x=L: 1, y=0: 2, y=W: 3, z=0: 4, z=T: 5, anything else (notches): 6.
    template <int dim>
    void number_box_faces(const MeshParameters &p, Triangulation<dim> &tria)
    {
      const Point<dim> corner = box_corner<dim>(p);
      const double tol = 1e-9 * p.length;
      for (const auto &cell : tria.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
          {
            types::boundary_id id = 6;
            for (unsigned int d = 0; d < dim; ++d)
            {
              if (std::abs(face->center()[d]) < tol)
                id = 2 * d;
              else if (std::abs(face->center()[d] - corner[d]) < tol)
                id = 2 * d + 1;
            }
            face->set_boundary_id(id);
          }
    }

    /// The bar with notches of the given depth and width at x = L/2, centred on whole cells:
    /// cut from y = 0 and from y = W (@p both_sides) or from y = 0 only.
    template <int dim>
    void notched_box(const MeshParameters &p, const bool both_sides, Triangulation<dim> &tria)
    {
      const double h = p.coarse_cell_size;
      const auto n = box_cells<dim>(p);
      const unsigned int depth = cells_along(p.notch_depth, h, "Notch depth");
      const unsigned int width = cells_along(p.notch_width, h, "Notch width");
      const unsigned int notches = both_sides ? 2 : 1;
      if ((n[0] - width) % 2 != 0 || notches * depth >= n[1])
        throw std::runtime_error("Mesh: the notch" + std::string(both_sides ? "es" : "") +
                                 " must be centred on whole cells (Length - Notch width an even "
                                 "number of cells) and leave a ligament (" +
                                 (both_sides ? "2 " : "") + "Notch depth < Width)");
      Triangulation<dim> box;
      GridGenerator::subdivided_hyper_rectangle(box, n, Point<dim>(), box_corner<dim>(p));
      std::set<typename Triangulation<dim>::active_cell_iterator> notch;
      for (const auto &cell : box.active_cell_iterators())
      {
        const Point<dim> c = cell->center();
        if (std::abs(c[0] - 0.5 * p.length) < 0.5 * p.notch_width &&
            (c[1] < p.notch_depth || (both_sides && c[1] > p.width - p.notch_depth)))
          notch.insert(cell);
      }
      GridGenerator::create_triangulation_with_removed_cells(box, notch, tria);
    }

    /// The notched beam's load patch, taken out of the top face (3): the faces whose centres lie
    /// within Load width of x = L/2, 9 (symmetric, as the mesh is about x = L/2).
    template <int dim>
    void number_load_patch(const MeshParameters &p, Triangulation<dim> &tria)
    {
      for (const auto &cell : tria.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary() && face->boundary_id() == 3 &&
              std::abs(face->center()[0] - 0.5 * p.length) < 0.5 * p.load_width)
            face->set_boundary_id(9);
    }
  } // namespace

  template <int dim>
  void make_coarse_mesh(const MeshParameters &p, Triangulation<dim> &tria)
  {
    if (p.type == "bar")
    {
      GridGenerator::subdivided_hyper_rectangle(tria, box_cells<dim>(p), Point<dim>(),
                                                box_corner<dim>(p));
      number_box_faces(p, tria);
    }
    else if (p.type == "notched bar")
    {
      notched_box(p, true, tria);
      number_box_faces(p, tria);
    }
    else if (p.type == "notched beam")
    {
      notched_box(p, false, tria);
      number_box_faces(p, tria);
      number_load_patch(p, tria);
    }
    else if (p.type == "plate with hole")
    {
      if (!(p.length >= p.width && p.hole_radius < 0.5 * p.width))
        throw std::runtime_error("Mesh: plate with hole needs Length >= Width and "
                                 "Hole radius < Width/2");
      Point<dim> centre;
      centre[0] = 0.5 * p.length;
      centre[1] = 0.5 * p.width;
      // The square around the hole reaches half-way from the hole to the plate's edges; the
      // rest is padding (deal.II's transfinite blending needs non-empty pads).
      const double square = 0.5 * (p.hole_radius + 0.5 * p.width);
      const double pad_y = 0.5 * p.width - square, pad_x = 0.5 * p.length - square;
      GridGenerator::plate_with_a_hole(tria, p.hole_radius, square, pad_y, pad_y, pad_x, pad_x,
                                       centre, 0, 1, p.thickness, 2, true);
    }
    else if (p.type == "quarter annulus")
    {
      if (dim != 2)
        throw std::runtime_error("Mesh: 'quarter annulus' exists in 2D only (Dimension = 2)");
      if (!(p.inner_radius < p.outer_radius))
        throw std::runtime_error("Mesh: quarter annulus needs Inner radius < Outer radius");
      GridGenerator::quarter_hyper_shell(tria, Point<dim>(), p.inner_radius, p.outer_radius, 0,
                                         true);
    }
    else if (p.type == "gmsh")
    {
      std::ifstream in(p.file);
      if (p.file.empty() || !in)
        throw std::runtime_error("Mesh/File: cannot open mesh file '" + p.file +
                                 "' (give the path of a Gmsh .msh file, relative to the "
                                 "directory fe2dem runs in)");
      GridIn<dim> grid_in;
      grid_in.attach_triangulation(tria);
      try
      {
        grid_in.read_msh(in);
      }
      catch (const std::exception &e)
      {
        throw std::runtime_error("Mesh/File: cannot read '" + p.file + "' as a " +
                                 std::to_string(dim) + "D Gmsh mesh: " + e.what());
      }
    }
    else
      throw std::runtime_error("Mesh/Type: unknown mesh type '" + p.type + "'");

    if (p.distortion > 0.0)
      GridTools::distort_random(p.distortion, tria, true, 42);
  }

  template <int dim>
  void check_boundary_ids(const Triangulation<dim> &tria, const BoundaryConditions &conditions,
                          const std::string &mesh_type)
  {
    const std::vector<types::boundary_id> present = tria.get_boundary_ids();
    for (const auto id : conditions.boundary_ids())
      if (std::find(present.begin(), present.end(), id) == present.end())
      {
        std::string list;
        for (const auto i : present)
          list += (list.empty() ? "" : ", ") + std::to_string(i);
        throw std::runtime_error("Boundary conditions: boundary id " + std::to_string(id) +
                                 " does not exist on this mesh (Mesh/Type = '" + mesh_type +
                                 "' has boundary ids " + list + ")");
      }
  }

  template void make_coarse_mesh<2>(const MeshParameters &, Triangulation<2> &);
  template void make_coarse_mesh<3>(const MeshParameters &, Triangulation<3> &);
  template void check_boundary_ids<2>(const Triangulation<2> &, const BoundaryConditions &,
                                      const std::string &);
  template void check_boundary_ids<3>(const Triangulation<3> &, const BoundaryConditions &,
                                      const std::string &);
} // namespace fe2dem::fem
