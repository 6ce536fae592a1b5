/**
 * @class   vtkMesh2FabFabricationWriter
 * @brief   writes the fabrication package of a formed Mesh2Fab model
 *
 * What a maker takes to the workshop, into the folder FileName:
 * - `parts/NN_name.stl`: one binary STL per part, NN its index;
 * - `model.obj`: every part, an object each;
 * - `cutlist.csv` and `joints.csv`: the tables of
 *   vtkMesh2FabFabricationSpecification (its lengths in the model's units and
 *   in millimetres, the columns named so);
 * - `markers.vtp`: weld seams and fastener axes, where input 1 gives them
 *   (output 2 of vtkMesh2FabJointForming);
 * - `workshop/`, unless Workshop is off: the plan of vtkMesh2FabWorkshopPlan
 *   (the catalogue of CatalogueFile, else the project's), as
 *   `purchases.csv` (what to buy), `parts.csv` (each part's stock, mass, cost
 *   and place in the cutting layout), `stability.csv`, `assembly.csv` (the
 *   order of assembly, a step per part), and the cutting
 *   diagrams `cutting.svg`, `cutting.pdf` and `cutting.png` (labelled with the parts'
 *   numbers and names, as in `parts/`), and the part drawings
 *   (`drawings.pdf`, a page per distinct part, and `drawings/NN_name.svg`
 *   and `.png`:
 *   three views, the overall dimensions, every joint's position from the
 *   reference faces); always in millimetres;
 * - `package.json`: the unit, the millimetres per model unit, every part's
 *   name, material and file, how each joint was made (counts of
 *   JointStatus), the workshop's totals (mass, cost, material used,
 *   over-size parts, stability, the assembly's steps), and the list of files.
 *
 * Lengths of the meshes and markers are in millimetres unless LengthUnit says
 * the model's own units; the unit is named in the STL headers, the OBJ's first
 * comment and package.json. Millimetres per model unit: MillimetresPerUnit,
 * else the model's DesignMillimetresPerUnit (from Mesh2Fab Design Check), else
 * guessed from the model's size as the command line's `--units auto` does
 * (a chair of 0.9 is in metres, of 90 in centimetres, of 900 in millimetres).
 *
 * The folder is made if it does not exist. Nothing is lost without being
 * asked: a folder that is not empty is refused unless Overwrite is on, and
 * then only the files of the previous package (its manifest) and the ones the
 * new package writes are replaced; the package is written into a staging
 * folder and moved into place whole, so that a failure leaves the previous
 * package as it was. WriteInPlace writes straight into the folder, for a
 * caller that stages the folder itself (the command line).
 *
 * In ParaView: File > Save Data on a formed model, as a "Mesh2Fab fabrication
 * package (*.m2fab)"; the name given is the package's folder.
 */
#ifndef vtkMesh2FabFabricationWriter_h
#define vtkMesh2FabFabricationWriter_h

#include "mesh2fabFiltersModule.h" // For export macro

#include "vtkSmartPointer.h" // For the tables
#include "vtkPolyData.h"     // For the exploded view
#include "vtkTable.h"        // For the tables
#include "vtkWriter.h"

#include <string> // For the written files
#include <vector> // For the written files

namespace mesh2fab
{
struct PolyDataModel;
}

class MESH2FABFILTERS_EXPORT vtkMesh2FabFabricationWriter : public vtkWriter
{
public:
  static vtkMesh2FabFabricationWriter* New();
  vtkTypeMacro(vtkMesh2FabFabricationWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The package's folder. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /** Write into a folder that is not empty, replacing the previous package (default off). */
  vtkSetMacro(Overwrite, bool);
  vtkGetMacro(Overwrite, bool);
  vtkBooleanMacro(Overwrite, bool);
  ///@}

  enum LengthUnits
  {
    MILLIMETRES = 0,
    MODEL_UNITS = 1,
  };
  ///@{
  /** The unit of the meshes' and markers' lengths (default MILLIMETRES). */
  vtkSetClampMacro(LengthUnit, int, MILLIMETRES, MODEL_UNITS);
  vtkGetMacro(LengthUnit, int);
  ///@}

  ///@{
  /** Millimetres per model unit; 0 (the default): from the model (see above). */
  vtkSetClampMacro(MillimetresPerUnit, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MillimetresPerUnit, double);
  ///@}

  ///@{
  /** Write the workshop plan (default on). */
  vtkSetMacro(Workshop, bool);
  vtkGetMacro(Workshop, bool);
  vtkBooleanMacro(Workshop, bool);
  ///@}

  ///@{
  /** The workshop's catalogue of stock (the form of Data/workshop.json); empty: the project's. */
  vtkSetStringMacro(CatalogueFile);
  vtkGetStringMacro(CatalogueFile);
  ///@}

  ///@{
  /** Write straight into the folder, without staging (default off). */
  vtkSetMacro(WriteInPlace, bool);
  vtkGetMacro(WriteInPlace, bool);
  vtkBooleanMacro(WriteInPlace, bool);
  ///@}

  /** The files of the last package written, relative to its folder, in order. */
  const std::vector<std::string>& GetWrittenFiles() const { return this->WrittenFiles; }
  /** The millimetres per model unit the last package used. */
  vtkGetMacro(UsedMillimetresPerUnit, double);
  /** The workshop's totals of the last package, as the JSON text of package.json's "workshop"; empty without one. */
  const std::string& GetWorkshopSummary() const { return this->WorkshopSummary; }
  /** The assembly order and the exploded view of the last package's workshop (null without one). */
  vtkTable* GetAssembly() const { return this->Assembly; }
  vtkPolyData* GetExplodedView() const { return this->ExplodedView; }
  /** The cut list and the joint list of the last package. */
  vtkTable* GetCutList() const { return this->CutList; }
  vtkTable* GetJointList() const { return this->JointList; }

protected:
  vtkMesh2FabFabricationWriter();
  ~vtkMesh2FabFabricationWriter() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  bool Overwrite = false;
  int LengthUnit = MILLIMETRES;
  double MillimetresPerUnit = 0.0;
  bool WriteInPlace = false;
  bool Workshop = true;
  char* CatalogueFile = nullptr;
  std::vector<std::string> WrittenFiles;
  double UsedMillimetresPerUnit = 0.0;
  std::string WorkshopSummary;
  vtkSmartPointer<vtkTable> Assembly;
  vtkSmartPointer<vtkPolyData> ExplodedView;
  vtkSmartPointer<vtkTable> CutList;
  vtkSmartPointer<vtkTable> JointList;

private:
  vtkMesh2FabFabricationWriter(const vtkMesh2FabFabricationWriter&) = delete;
  void operator=(const vtkMesh2FabFabricationWriter&) = delete;
  bool WritePackage(const std::string& folder, mesh2fab::PolyDataModel& read, std::string& error);
};

#endif
