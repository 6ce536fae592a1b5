/**
 * @class   vtkMesh2FabPartReader
 * @brief   reads a multi-part furniture model: one OBJ, a folder of part files, or one mesh
 *
 * FileName may name:
 * - a Wavefront OBJ file: every `o` or `g` statement becomes a part named by
 *   it (when the file has at most one group, see SplitByConnectivity);
 * - a folder of per-part mesh files (.obj, .ply, .stl, .vtp, sorted by name),
 *   each one part named by its file name without extension: the layout of
 *   PartNet and of the IKEA-Manuals-at-Work parts;
 * - a single PLY, STL or VTP mesh. A VTP that already has a PartId cell array
 *   keeps its parts; otherwise parts are found by face connectivity (section
 *   4.1 of the paper), coincident vertices merged.
 *
 * The output is a Mesh2Fab model: triangles with the PartId and Material cell
 * arrays and the PartName and PartMaterial field arrays
 * (vtkMesh2FabArrayNames.h). Polygons are triangulated. OBJ input (a file,
 * or a folder of OBJ parts) gets ModelUpAxis (0, 1, 0): OBJ models are +Y up
 * by convention.
 *
 * A folder of part files with a tag sidecar, `mesh2fab-tags.json` (its form in
 * Filters/Core/TagFile.h: the category, every part's material, joint types),
 * is read tagged: the model is analysed (default options, for the contacts
 * the joints are on) and the tags applied, so the output carries the
 * materials, ModelCategory and JointType; a sidecar that does not fit the
 * parts is an error that names the entry. ReadTags off ignores the sidecar;
 * TagFileName names a sidecar kept apart from the models.
 *
 * @sa vtkMesh2FabPartAnalysis
 */
#ifndef vtkMesh2FabPartReader_h
#define vtkMesh2FabPartReader_h

#include "mesh2fabFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class MESH2FABFILTERS_EXPORT vtkMesh2FabPartReader : public vtkPolyDataAlgorithm
{
public:
  static vtkMesh2FabPartReader* New();
  vtkTypeMacro(vtkMesh2FabPartReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The OBJ file, folder of part files, or single mesh to read.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Where a single file has no part structure (an OBJ with at most one group, a
   * PLY, STL or VTP without PartId), split it into parts by face connectivity.
   * On by default, as the paper does; off keeps the file as one part.
   */
  vtkSetMacro(SplitByConnectivity, bool);
  vtkGetMacro(SplitByConnectivity, bool);
  vtkBooleanMacro(SplitByConnectivity, bool);
  ///@}

  ///@{
  /**
   * Apply the tag sidecar of a folder of part files (on by default).
   */
  vtkSetMacro(ReadTags, bool);
  vtkGetMacro(ReadTags, bool);
  vtkBooleanMacro(ReadTags, bool);
  ///@}

  ///@{
  /**
   * A tag file to apply instead of the folder's own `mesh2fab-tags.json`
   * (tags kept apart from the models); empty by default. Named, it must exist.
   */
  vtkSetStringMacro(TagFileName);
  vtkGetStringMacro(TagFileName);
  ///@}

  /** Whether the last model read was tagged by a sidecar. */
  vtkGetMacro(Tagged, bool);

  /**
   * Whether this reader can read `name` (a file it knows, or a folder holding
   * at least one part file): 1 or 0.
   */
  static int CanReadFile(const char* name);

protected:
  vtkMesh2FabPartReader();
  ~vtkMesh2FabPartReader() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  bool SplitByConnectivity = true;
  bool ReadTags = true;
  char* TagFileName = nullptr;
  bool Tagged = false;

private:
  vtkMesh2FabPartReader(const vtkMesh2FabPartReader&) = delete;
  void operator=(const vtkMesh2FabPartReader&) = delete;
};

#endif
