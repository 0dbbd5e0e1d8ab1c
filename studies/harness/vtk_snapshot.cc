#include "studies/harness/vtk_snapshot.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "studies/harness/output_directory.h"

namespace studies {

namespace {
void write_poly_data(const std::string& path, vtkPolyData* data, double time) {
  for (const char* name : {"TimeValue", "TIME"}) {
    vtkNew<vtkDoubleArray> time_array;
    time_array->SetName(name);
    time_array->SetNumberOfTuples(1);
    time_array->SetValue(0, time);
    data->GetFieldData()->AddArray(time_array);
  }
  // Written to memory and then to the disk by write_file: a full disk fails one write() with its
  // reason (VTK's writer frees its arrays twice when the disk fills under it).
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->WriteToOutputStringOn();
  writer->SetInputData(data);
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1) throw std::runtime_error("VTK: cannot make the snapshot '" + path + "' in memory");
  OutputDirectory::write_file(path, writer->GetOutputString());
}
}  // namespace

void write_particle_snapshot(const std::string& path, const sph::Particles& particles, double time,
                             const std::vector<PointArray>& extra) {
  const vtkIdType n = static_cast<vtkIdType>(particles.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> vertices;
  vtkNew<vtkDoubleArray> velocity, density, pressure;
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  velocity->SetNumberOfTuples(n);
  density->SetName("density");
  density->SetNumberOfTuples(n);
  pressure->SetName("pressure");
  pressure->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> kind;
  kind->SetName("kind");
  kind->SetNumberOfTuples(n);
  vtkNew<vtkIdTypeArray> id;
  id->SetName("id");
  id->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i) {
    points->SetPoint(i, particles.x[i], particles.y[i], 0.0);
    vertices->InsertNextCell(1, &i);
    velocity->SetTuple3(i, particles.vx[i], particles.vy[i], 0.0);
    density->SetValue(i, particles.rho[i]);
    pressure->SetValue(i, particles.p[i]);
    kind->SetValue(i, static_cast<unsigned char>(particles.kind[i]));
    id->SetValue(i, particles.id[i]);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetVerts(vertices);
  data->GetPointData()->AddArray(velocity);
  data->GetPointData()->AddArray(density);
  data->GetPointData()->AddArray(pressure);
  data->GetPointData()->AddArray(kind);
  data->GetPointData()->AddArray(id);
  // With several cells, the cell each membrane and cytoplasm particle belongs to (-1: none).
  if (std::any_of(particles.cell.begin(), particles.cell.end(), [](std::int32_t c) { return c > 0; })) {
    vtkNew<vtkIntArray> cell;
    cell->SetName("cell");
    cell->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i) cell->SetValue(i, particles.cell[i]);
    data->GetPointData()->AddArray(cell);
  }
  for (const PointArray& a : extra) {
    if (a.components < 1 || a.values.size() != std::size_t(a.components) * particles.size())
      throw std::invalid_argument("VTK: point array '" + a.name + "' does not have " + std::to_string(a.components) +
                                  " values per particle");
    vtkNew<vtkDoubleArray> array;
    array->SetName(a.name.c_str());
    array->SetNumberOfComponents(a.components);
    array->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
      for (int c = 0; c < a.components; ++c) array->SetComponent(i, c, a.values[std::size_t(i) * a.components + c]);
    data->GetPointData()->AddArray(array);
  }
  write_poly_data(path, data, time);
}


void write_membrane_snapshot(const std::string& path, const MembraneSnapshot& membrane, double time) {
  write_membrane_snapshot(path, std::vector<MembraneSnapshot>{membrane}, time);
}

void write_membrane_snapshot(const std::string& path, const std::vector<MembraneSnapshot>& membranes, double time) {
  vtkIdType total = 0;
  for (const MembraneSnapshot& membrane : membranes) {
    const std::size_t size = membrane.contour.size();
    if (membrane.velocity.size() != size || membrane.rest_length.size() != size || membrane.id.size() != size)
      throw std::invalid_argument("VTK: the membrane snapshot has " + std::to_string(size) + " points but " +
                                  std::to_string(membrane.velocity.size()) + " velocities, " +
                                  std::to_string(membrane.rest_length.size()) + " rest lengths and " +
                                  std::to_string(membrane.id.size()) + " ids");
    total += static_cast<vtkIdType>(size);
  }
  const bool several = membranes.size() > 1;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(total);
  vtkNew<vtkDoubleArray> velocity, strain;
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  velocity->SetNumberOfTuples(total);
  strain->SetName("strain");
  strain->SetNumberOfTuples(total);
  vtkNew<vtkIdTypeArray> id, point_cell, line_cell;
  id->SetName("id");
  id->SetNumberOfTuples(total);
  point_cell->SetName("cell");
  line_cell->SetName("cell");
  vtkNew<vtkCellArray> lines;
  vtkIdType first = 0;
  for (std::size_t c = 0; c < membranes.size(); ++c) {
    const MembraneSnapshot& membrane = membranes[c];
    const sph::Contour& contour = membrane.contour;
    const std::size_t size = contour.size();
    auto edge_strain = [&](std::size_t k) {  // edge k: point k to k + 1
      const std::size_t next = (k + 1) % size;
      return std::hypot(contour.x[next] - contour.x[k], contour.y[next] - contour.y[k]) / membrane.rest_length[k] -
             1.0;
    };
    for (std::size_t k = 0; k < size; ++k) {
      const vtkIdType i = first + static_cast<vtkIdType>(k);
      points->SetPoint(i, contour.x[k], contour.y[k], 0.0);
      velocity->SetTuple3(i, membrane.velocity[k][0], membrane.velocity[k][1], 0.0);
      strain->SetValue(i, 0.5 * (edge_strain((k + size - 1) % size) + edge_strain(k)));
      id->SetValue(i, membrane.id[k]);
      if (several) point_cell->InsertNextValue(static_cast<vtkIdType>(c));
    }
    const vtkIdType n = static_cast<vtkIdType>(size);
    lines->InsertNextCell(n + 1);
    for (vtkIdType i = 0; i <= n; ++i) lines->InsertCellPoint(first + i % n);  // closed: back to the first point
    if (several) line_cell->InsertNextValue(static_cast<vtkIdType>(c));
    first += n;
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(lines);
  data->GetPointData()->AddArray(velocity);
  data->GetPointData()->AddArray(strain);
  data->GetPointData()->AddArray(id);
  if (several) {
    data->GetPointData()->AddArray(point_cell);
    data->GetCellData()->AddArray(line_cell);
  }
  write_poly_data(path, data, time);
}

void PvdCollection::add(double time, const std::string& relative_file) {
  entries_.emplace_back(time, relative_file);
  write();
}

void PvdCollection::write() const {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  out << std::setprecision(17);
  for (const auto& [time, file] : entries_)
    out << "    <DataSet timestep=\"" << time << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  OutputDirectory::write_file(path_, out.str());
}

}  // namespace studies
