// Field output (VTU/PVTU + PVD) of Solid<dim>, and the PVD and curve records.
#include "output.h"

#include "solid.h"

#include <deal.II/base/data_out_base.h>
#include <deal.II/numerics/data_out.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <istream>
#include <sstream>
#include <stdexcept>

namespace fe2dem::fem
{
  using namespace dealii;

  void write_file_atomically(const std::string &path, const std::string &content)
  {
    const std::string temporary = path + ".tmp";
    {
      std::ofstream out(temporary, std::ios::binary);
      out << content;
      if (!out)
        throw std::runtime_error("cannot write '" + temporary +
                                 "' (is the output directory "
                                 "writable and the disk not full?)");
    }
    std::filesystem::rename(temporary, path);
  }

  void PvdLog::write(const std::string &path) const
  {
    std::ostringstream out;
    DataOutBase::write_pvd_record(out, entries);
    write_file_atomically(path, out.str());
  }

  void PvdLog::save(std::ostream &out) const
  {
    out << entries.size() << '\n' << std::setprecision(17);
    for (const auto &[t, file] : entries)
      out << t << ' ' << file << '\n';
  }

  void PvdLog::load(std::istream &in)
  {
    std::size_t n = 0;
    in >> n;
    entries.resize(n);
    for (auto &[t, file] : entries)
      in >> t >> file;
  }

  void CurveLog::write(const std::string &path) const
  {
    std::ostringstream out;
    for (std::size_t i = 0; i < header.size(); ++i)
      out << (i ? "," : "") << header[i];
    out << '\n' << std::setprecision(12);
    for (const auto &row : rows)
    {
      for (std::size_t i = 0; i < row.size(); ++i)
        out << (i ? "," : "") << row[i];
      out << '\n';
    }
    write_file_atomically(path, out.str());
  }

  void CurveLog::save(std::ostream &out) const
  {
    out << header.size() << '\n';
    for (const auto &h : header)
      out << h << '\n';
    out << rows.size() << '\n' << std::setprecision(17);
    for (const auto &row : rows)
    {
      out << row.size();
      for (const double v : row)
        out << ' ' << v;
      out << '\n';
    }
  }

  void CurveLog::load(std::istream &in)
  {
    std::size_t n = 0;
    in >> n;
    header.resize(n);
    for (auto &h : header)
      in >> h;
    in >> n;
    rows.resize(n);
    for (auto &row : rows)
    {
      in >> n;
      row.resize(n);
      for (auto &v : row)
        in >> v;
    }
  }

  template <int dim>
  void Solid<dim>::write_fields(const unsigned int step)
  {
    // Quadrature-point quantities are written as cell averages.
    const char axis[] = {'x', 'y', 'z'};
    const auto names = material->internal_variable_names();
    const auto n_cells = triangulation.n_active_cells();
    const auto n_tensor = SymmetricTensor<2, dim>::n_independent_components;
    std::vector<Vector<float>> strain(n_tensor, Vector<float>(n_cells));
    std::vector<Vector<float>> stress(n_tensor, Vector<float>(n_cells));
    std::vector<Vector<float>> internal(names.size(), Vector<float>(n_cells));
    Vector<float> von_mises(n_cells), rank(n_cells);

    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        const auto c = cell->active_cell_index();
        const auto data = qp_data.get_data(cell);
        const double w = 1.0 / data.size();
        for (const auto &d : data)
        {
          for (unsigned int k = 0; k < n_tensor; ++k)
          {
            const auto index = SymmetricTensor<2, dim>::unrolled_to_component_indices(k);
            strain[k][c] += w * d->committed_strain[index];
            stress[k][c] += w * d->response.stress[index];
          }
          const auto s = deviator(d->response.stress);
          von_mises[c] += w * std::sqrt(1.5 * s * s);
          const auto v = d->point->internal_variables();
          for (unsigned int k = 0; k < names.size(); ++k)
            internal[k][c] += w * v[k];
        }
        rank[c] = triangulation.locally_owned_subdomain();
      }

    DataOut<dim> data_out;
    data_out.attach_dof_handler(dof_handler);
    std::vector<DataComponentInterpretation::DataComponentInterpretation> vector_kind(
        dim, DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(ghosted_solution, std::vector<std::string>(dim, "displacement"),
                             DataOut<dim>::type_dof_data, vector_kind);
    for (unsigned int k = 0; k < n_tensor; ++k)
    {
      const auto index = SymmetricTensor<2, dim>::unrolled_to_component_indices(k);
      std::string ij = {axis[index[0]], axis[index[1]]};
      data_out.add_data_vector(strain[k], "strain_" + ij);
      data_out.add_data_vector(stress[k], "stress_" + ij);
    }
    data_out.add_data_vector(von_mises, "von_mises_stress");
    for (unsigned int k = 0; k < names.size(); ++k)
      data_out.add_data_vector(internal[k], names[k]);
    data_out.add_data_vector(rank, "mpi_rank");
    data_out.build_patches(mapping, prm.degree, DataOut<dim>::curved_inner_cells);

    const std::string &dir = prm.output.directory;
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      std::filesystem::create_directories(dir);
    MPI_Barrier(comm);
    const std::string pvtu =
        data_out.write_vtu_with_pvtu_record(dir + "/", "solution", step, comm, 4);
    pvd.add(current_time, pvtu);
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      pvd.write(dir + "/solution.pvd");
  }

  template void Solid<2>::write_fields(unsigned int);
  template void Solid<3>::write_fields(unsigned int);
} // namespace fe2dem::fem
