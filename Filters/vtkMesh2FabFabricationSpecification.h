/**
 * @class   vtkMesh2FabFabricationSpecification
 * @brief   the cut list and the joint list of a Mesh2Fab model
 *
 * Section 4.5 of "Mesh2Fab: Reforming Shapes for Material-specific
 * Fabrication", "Generating Fabrication Specifications": what a maker needs to
 * build the model.
 *
 * Input: an analysed model, best with joints (Mesh2Fab Joint Inference).
 *
 * Output 0, the cut list (vtkTable), one row per group of identical parts
 * (a class of the repetition graph with one material): Parts (their names),
 * Count, Material, Shape (bar, bent, board, block), Length, Width, Thickness
 * (the OBB sides, longest first) and StockThickness (the voted d*: a board's
 * thickness, a tube's wall) in the model's units, and the same four in
 * millimetres (LengthMm, ...) by MillimetresPerUnit.
 *
 * Output 1, the joint list (vtkTable), one row per contact: Contact, PartA,
 * PartB, JointType, Tenon, Mortise (part names, empty where the joint has no
 * tenon), Confidence, Ambiguous, Angle (degrees), and for tenon joints
 * TenonThicknessMm, TenonWidthMm, TenonLengthMm.
 *
 * Both show in ParaView's spreadsheet view.
 */
#ifndef vtkMesh2FabFabricationSpecification_h
#define vtkMesh2FabFabricationSpecification_h

#include "mesh2fabFiltersModule.h" // For export macro
#include <limits>

#include "vtkTableAlgorithm.h"

class MESH2FABFILTERS_EXPORT vtkMesh2FabFabricationSpecification : public vtkTableAlgorithm
{
public:
  static vtkMesh2FabFabricationSpecification* New();
  vtkTypeMacro(vtkMesh2FabFabricationSpecification, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Millimetres per model unit (default 1000: models in metres). */
  vtkSetClampMacro(MillimetresPerUnit, double, std::numeric_limits<double>::min(), VTK_DOUBLE_MAX);
  vtkGetMacro(MillimetresPerUnit, double);
  ///@}
  ///@{
  /** A tenon's thickness as a fraction of its part's thickness (default 1/3). */
  vtkSetClampMacro(TenonThicknessFraction, double, 0.01, 1.0);
  vtkGetMacro(TenonThicknessFraction, double);
  ///@}
  ///@{
  /** A tenon's width as a fraction of its part's width (default 2/3). */
  vtkSetClampMacro(TenonWidthFraction, double, 0.01, 1.0);
  vtkGetMacro(TenonWidthFraction, double);
  ///@}
  ///@{
  /** How far a tenon enters, as a fraction of the mortise part's depth (default 2/3). */
  vtkSetClampMacro(TenonDepthFraction, double, 0.01, 1.0);
  vtkGetMacro(TenonDepthFraction, double);
  ///@}

protected:
  vtkMesh2FabFabricationSpecification();
  ~vtkMesh2FabFabricationSpecification() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MillimetresPerUnit = 1000.0;
  double TenonThicknessFraction = 1.0 / 3.0;
  double TenonWidthFraction = 2.0 / 3.0;
  double TenonDepthFraction = 2.0 / 3.0;

private:
  vtkMesh2FabFabricationSpecification(const vtkMesh2FabFabricationSpecification&) = delete;
  void operator=(const vtkMesh2FabFabricationSpecification&) = delete;
};

#endif
