#include "nami/io/ParticleVtk.hpp"

#include "nami/core/InputError.hpp"
#include "nami/io/AtomicFile.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace nami {

namespace {

template <class Index>
vtkNew<vtkDoubleArray> scalarArray(const char* name, const std::vector<double>& v, Index index) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfValues(vtkIdType(v.size()));
    for (size_t k = 0; k < v.size(); ++k)
        a->SetValue(vtkIdType(k), v[index(k)]);
    return a;
}

vtkDataArray* requireArray(vtkUnstructuredGrid* grid, const char* name, int components,
                           const std::string& path) {
    vtkDataArray* a = grid->GetPointData()->GetArray(name);
    if (!a || a->GetNumberOfComponents() != components ||
        a->GetNumberOfTuples() != grid->GetNumberOfPoints())
        throw InputError(path + ": not a NamiSPH particle file (point array '" + name +
                         "' missing or of the wrong size)");
    return a;
}

} // namespace

void writeParticlesVtu(const std::string& path, const Particles& pa, const ParticleFileInfo& info,
                       const std::vector<std::size_t>* order) {
    const vtkIdType n = vtkIdType(pa.size());
    if (order && order->size() != pa.size())
        throw std::logic_error("writeParticlesVtu: the order does not list every particle");
    const auto index = [order](std::size_t k) { return order ? (*order)[k] : k; };
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    for (vtkIdType k = 0; k < n; ++k)
        points->SetPoint(k, pa.x[index(k)], 0.0, pa.z[index(k)]);

    // One vertex cell per particle, in 32-bit storage (half VTK's default's memory).
    vtkNew<vtkCellArray> cells;
    cells->Use32BitStorage();
    cells->AllocateExact(n, n);
    for (vtkIdType i = 0; i < n; ++i)
        cells->InsertNextCell(1, &i);

    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(points);
    grid->SetCells(VTK_VERTEX, cells);

    vtkNew<vtkTypeInt64Array> id;
    id->SetName("id");
    id->SetNumberOfValues(n);
    vtkNew<vtkIntArray> type;
    type->SetName("type");
    type->SetNumberOfValues(n);
    vtkNew<vtkDoubleArray> velocity;
    velocity->SetName("velocity");
    velocity->SetNumberOfComponents(3);
    velocity->SetNumberOfTuples(n);
    for (vtkIdType k = 0; k < n; ++k) {
        const std::size_t i = index(std::size_t(k));
        id->SetValue(k, pa.id[i]);
        type->SetValue(k, pa.type[i]);
        velocity->SetTuple3(k, pa.vx[i], 0.0, pa.vz[i]);
    }
    vtkPointData* pd = grid->GetPointData();
    pd->AddArray(id);
    pd->AddArray(type);
    pd->AddArray(velocity);
    pd->AddArray(scalarArray("pressure", pa.p, index));
    pd->AddArray(scalarArray("density", pa.rho, index));
    pd->AddArray(scalarArray("mass", pa.m, index));

    vtkNew<vtkDoubleArray> timeValue;
    timeValue->SetName("TimeValue");
    timeValue->InsertNextValue(info.time);
    vtkNew<vtkTypeInt64Array> step;
    step->SetName("step");
    step->InsertNextValue(info.step);
    grid->GetFieldData()->AddArray(timeValue);
    grid->GetFieldData()->AddArray(step);

    writeAtomically(path, [&](const std::string& tmp) {
        vtkNew<vtkXMLUnstructuredGridWriter> writer;
        writer->SetFileName(tmp.c_str());
        writer->SetInputData(grid);
        writer->SetDataModeToBinary();
        writer->SetCompressorTypeToZLib();
        if (writer->Write() != 1) throw std::runtime_error("VTK could not write '" + tmp + "'");
    });
}

Particles readParticlesVtu(const std::string& path, ParticleFileInfo* info) {
    if (!std::filesystem::exists(path)) throw InputError(path + ": file not found");
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    if (!reader->CanReadFile(path.c_str()))
        throw InputError(path + ": not a VTK XML unstructured grid (.vtu) file");
    reader->SetFileName(path.c_str());
    // A damaged file is reported once, by us, with its name; VTK's own multi-line log of
    // the parse error would bury that message.
    const int display = vtkObject::GetGlobalWarningDisplay();
    vtkObject::GlobalWarningDisplayOff();
    reader->Update();
    vtkObject::SetGlobalWarningDisplay(display);
    vtkUnstructuredGrid* grid = reader->GetOutput();
    if (!grid || !grid->GetPoints())
        throw InputError(path + ": no points could be read (truncated or damaged file?)");

    const vtkIdType n = grid->GetNumberOfPoints();
    vtkDataArray* id = requireArray(grid, "id", 1, path);
    vtkDataArray* type = requireArray(grid, "type", 1, path);
    vtkDataArray* velocity = requireArray(grid, "velocity", 3, path);
    vtkDataArray* pressure = requireArray(grid, "pressure", 1, path);
    vtkDataArray* density = requireArray(grid, "density", 1, path);
    vtkDataArray* mass = requireArray(grid, "mass", 1, path);

    Particles pa;
    pa.resize(size_t(n));
    for (vtkIdType i = 0; i < n; ++i) {
        double pt[3];
        grid->GetPoint(i, pt);
        pa.x[i] = pt[0];
        pa.z[i] = pt[2];
        pa.vx[i] = velocity->GetComponent(i, 0);
        pa.vz[i] = velocity->GetComponent(i, 2);
        pa.p[i] = pressure->GetTuple1(i);
        pa.rho[i] = density->GetTuple1(i);
        pa.m[i] = mass->GetTuple1(i);
        pa.type[i] = int(type->GetTuple1(i));
        pa.id[i] = std::int64_t(id->GetTuple1(i));
    }
    // A state the solver would not have written (it stops before a non-finite value): said
    // here, with the particle, not as an instability at the first step.
    for (std::size_t i = 0; i < pa.size(); ++i) {
        const char* bad = nullptr;
        if (!std::isfinite(pa.x[i]) || !std::isfinite(pa.z[i]))
            bad = "a non-finite position";
        else if (!std::isfinite(pa.vx[i]) || !std::isfinite(pa.vz[i]))
            bad = "a non-finite velocity";
        else if (!std::isfinite(pa.p[i]))
            bad = "a non-finite pressure";
        else if (!(pa.rho[i] > 0) || !std::isfinite(pa.rho[i]))
            bad = "a density that is not a positive number";
        else if (!(pa.m[i] > 0) || !std::isfinite(pa.m[i]))
            bad = "a mass that is not a positive number";
        else if (pa.type[i] < int(ParticleType::Fluid) || pa.type[i] > int(ParticleType::Paddle))
            bad = "a type other than 0 (fluid), 1 (wall), 2 (paddle)";
        if (bad)
            throw InputError(path + ": particle id " + std::to_string(pa.id[i]) + " holds " + bad);
    }
    if (info) {
        *info = ParticleFileInfo{};
        vtkFieldData* fd = grid->GetFieldData();
        if (vtkDataArray* t = fd ? fd->GetArray("TimeValue") : nullptr)
            info->time = t->GetTuple1(0);
        if (vtkDataArray* s = fd ? fd->GetArray("step") : nullptr)
            info->step = long(s->GetTuple1(0));
    }
    return pa;
}

} // namespace nami
