/**
 * @file   vtkMesh2FabPackage.h
 * @brief  The files of Mesh2Fab's outputs: the model as VTP, its parts and
 *         contacts as CSV, and any table (cut list, joint list) as CSV.
 *
 * Shared by vtkMesh2FabFabricationWriter and the command line, so that a file
 * of a given name has the same columns whoever writes it. Each writer returns
 * false when the file cannot be written in full.
 */
#ifndef vtkMesh2FabPackage_h
#define vtkMesh2FabPackage_h

#include "mesh2fabFiltersModule.h" // For export macro

#include <string>

class vtkPolyData;
class vtkTable;

namespace mesh2fab
{

// A CSV field: quoted (quotes doubled) where it holds a comma, quote or newline.
MESH2FABFILTERS_EXPORT std::string csvQuote(const std::string& text);

// "TenonThicknessMm" -> "tenon_thickness_mm", "PartA" -> "part_a".
MESH2FABFILTERS_EXPORT std::string snakeCase(const std::string& name);

// Binary VTP, written to memory first and then to the file with every write
// checked (VTK's XML writer crashes when its stream fails part way, as on a
// full disk).
MESH2FABFILTERS_EXPORT bool writeVtp(vtkPolyData* data, const std::string& file);

// parts.csv: per part its index, name, material, OBB sides, thickness, area
// ratio and shape class (the model's units).
MESH2FABFILTERS_EXPORT bool writePartsCsv(vtkPolyData* model, const std::string& file);

// contacts.csv: per contact its parts, point, distance, angle and joint type,
// and where the angle stage ran, the angle before it, its feasibility and
// whether the contact is new.
MESH2FABFILTERS_EXPORT bool writeContactsCsv(vtkPolyData* model, const std::string& file);

// A table as CSV, the column names in snake case, NaN as N/A.
MESH2FABFILTERS_EXPORT bool writeTableCsv(vtkTable* table, const std::string& file);

} // namespace mesh2fab

#endif
