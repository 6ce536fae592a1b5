/**
 * @class   vtkMesh2FabFurnitureSource
 * @brief   procedural tagged furniture: the models of the example database
 *
 * Builds a chair, table, bed or cabinet in a wooden, metal or mixed style the
 * way such furniture is really built (see Filters/Core/Furniture.h): wooden
 * legs, aprons, rails, slats, boards and panels meeting at right angles;
 * metal tubes, bent frames, rods and sheet meeting at free angles; wooden
 * boards on metal frames. The seed chooses the design and every dimension,
 * in metres, z up, front towards -y.
 *
 * The output is an analysed Mesh2Fab model (every array of
 * vtkMesh2FabArrayNames.h) with its tags: PartMaterial, PartName,
 * ModelCategory, and a JointType on every contact (the vocabulary of
 * Filters/Core/Joints.h). Output port 1 holds the contact and repetition
 * graphs.
 */
#ifndef vtkMesh2FabFurnitureSource_h
#define vtkMesh2FabFurnitureSource_h

#include "mesh2fabFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class MESH2FABFILTERS_EXPORT vtkMesh2FabFurnitureSource : public vtkPolyDataAlgorithm
{
public:
  static vtkMesh2FabFurnitureSource* New();
  vtkTypeMacro(vtkMesh2FabFurnitureSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Categories
  {
    CHAIR = 0,
    TABLE = 1,
    BED = 2,
    CABINET = 3
  };
  enum Styles
  {
    WOOD = 0,
    METAL = 1,
    MIXED = 2
  };

  ///@{
  /** The kind of furniture: CHAIR, TABLE, BED or CABINET. */
  vtkSetClampMacro(Category, int, CHAIR, CABINET);
  vtkGetMacro(Category, int);
  ///@}

  ///@{
  /** WOOD, METAL, or MIXED (a metal frame with wooden boards). */
  vtkSetClampMacro(Style, int, WOOD, MIXED);
  vtkGetMacro(Style, int);
  ///@}

  ///@{
  /** Chooses the design and its dimensions; the same seed gives the same model. */
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /** Sides around a round tube or rod (default 20). */
  vtkSetClampMacro(TubeSegments, int, 6, 256);
  vtkGetMacro(TubeSegments, int);
  ///@}

protected:
  vtkMesh2FabFurnitureSource();
  ~vtkMesh2FabFurnitureSource() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Category = CHAIR;
  int Style = WOOD;
  int Seed = 1;
  int TubeSegments = 20;

private:
  vtkMesh2FabFurnitureSource(const vtkMesh2FabFurnitureSource&) = delete;
  void operator=(const vtkMesh2FabFurnitureSource&) = delete;
};

#endif
