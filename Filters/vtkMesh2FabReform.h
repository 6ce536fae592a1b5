/**
 * @class   vtkMesh2FabReform
 * @brief   stage 3 of Mesh2Fab: parts replaced from the database for their target material
 *
 * Section 4.3 of the paper. Every part gets a target material (the whole model
 * to wood or to metal, FLIP wood to metal and metal to wood, or per part by
 * PartTargets) and is replaced by the database part that sum-product loopy
 * belief propagation chooses for it (shape, target material, the database's
 * contact pairs, one choice for congruent parts). By default (Fit = DESIGN)
 * each replacement is fitted to the original part's box in every dimension its
 * material does not define (a board's thickness, a bar's or tube's section:
 * the original's where the target material's stock has it, else the
 * replacement's in real size), in the axis map that lies closest to the
 * original surface, and parts of several members in one mesh are reformed
 * member by member. Fit = PAPER aligns and scales along the longest axis only
 * (section 4.3). The parts are then moved back into contact by least squares
 * (equ:contact), the part with most contacts fixed.
 *
 * Input 0: an analysed model with materials (tagged, or from
 * vtkMesh2FabMaterialSuggestion). Input 1 (optional): a database; the default
 * database when not connected. Output 0: the reformed model, analysed anew,
 * with PartMaterial = the targets and PartSourceModel / PartSourcePart naming
 * the database parts used. Output 1: its contact and repetition graphs.
 */
#ifndef vtkMesh2FabReform_h
#define vtkMesh2FabReform_h

#include "mesh2fabFiltersModule.h" // For export macro
#include "vtkMesh2FabDatabaseStage.h"

class MESH2FABFILTERS_EXPORT vtkMesh2FabReform : public vtkMesh2FabDatabaseStage
{
public:
  static vtkMesh2FabReform* New();
  vtkTypeMacro(vtkMesh2FabReform, vtkMesh2FabDatabaseStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Targets
  {
    AS_LISTED = 0, // only the parts in PartTargets change; the others keep their material
    TO_WOOD = 1,
    TO_METAL = 2,
    FLIP = 3 // wood to metal, metal to wood
  };

  ///@{
  /** The target for the whole model: AS_LISTED, TO_WOOD, TO_METAL or FLIP (default). */
  vtkSetClampMacro(Target, int, AS_LISTED, FLIP);
  vtkGetMacro(Target, int);
  ///@}
  enum Fits
  {
    FIT_PAPER = 0, // section 4.3: scaled along the longest axis only
    FIT_DESIGN = 1 // fitted to the original's box, the material's section kept (default)
  };
  ///@{
  /** How replacements are sized and oriented: FIT_PAPER or FIT_DESIGN (default). */
  vtkSetClampMacro(Fit, int, FIT_PAPER, FIT_DESIGN);
  vtkGetMacro(Fit, int);
  ///@}
  ///@{
  /** Millimetres per model unit (1000 for metres); 0 (default) detects it from the size. */
  vtkSetClampMacro(MillimetresPerUnit, double, 0.0, VTK_DOUBLE_MAX); // 0: detect from the size
  vtkGetMacro(MillimetresPerUnit, double);
  ///@}
  ///@{
  /** With FIT_DESIGN, reform parts of several members member by member (default on). */
  vtkSetMacro(SplitMembers, bool);
  vtkGetMacro(SplitMembers, bool);
  vtkBooleanMacro(SplitMembers, bool);
  ///@}
  ///@{
  /**
   * With FIT_DESIGN, cut a board or sheet replacing a flat part to that
   * part's outline (a round top stays round) where it is not a rectangle
   * (default on); off, it is the database part's rectangle.
   */
  vtkSetMacro(CutOutlines, bool);
  vtkGetMacro(CutOutlines, bool);
  vtkBooleanMacro(CutOutlines, bool);
  ///@}
  ///@{
  /**
   * With FIT_DESIGN, shells (moulded seats) that no database part of their
   * target material fits within this fraction of the model's size keep their
   * own form, to be moulded, and are said (default 0.03); 0: always replaced.
   */
  vtkSetClampMacro(MouldedShellDistance, double, 0.0, 1.0);
  vtkGetMacro(MouldedShellDistance, double);
  ///@}
  ///@{
  /**
   * With FIT_DESIGN, contacts on a board's face are restored between the two
   * surfaces facing each other across the contact (a rail sunk into a thick
   * seat is pushed back out by its depth; default on); off, and with
   * FIT_PAPER, between the parts' points nearest the contact point, as the
   * paper.
   */
  vtkSetMacro(ContactNormals, bool);
  vtkGetMacro(ContactNormals, bool);
  vtkBooleanMacro(ContactNormals, bool);
  ///@}
  ///@{
  /** With ContactNormals, the weight of a contact's offset along its normal
   * against 1 across it (default 4). */
  vtkSetClampMacro(NormalWeight, double, 0.0, 1000.0);
  vtkGetMacro(NormalWeight, double);
  ///@}
  ///@{
  /**
   * Parts that stand on the floor are kept there: the floor is one more
   * contact of the contact solves (default on); off, as the paper, only the
   * parts' contacts.
   */
  vtkSetMacro(KeepFloor, bool);
  vtkGetMacro(KeepFloor, bool);
  vtkBooleanMacro(KeepFloor, bool);
  ///@}
  ///@{
  /**
   * With KeepFloor, the weight (against 1 for a contact) that keeps a
   * standing leg's foot where the original's stood across the floor
   * (default 0.25); 0: free to slide.
   */
  vtkSetClampMacro(FootAnchorWeight, double, 0.0, 1000.0);
  vtkGetMacro(FootAnchorWeight, double);
  ///@}
  ///@{
  /** A stock table (the form of Data/stock.json); empty: the project's. */
  vtkSetStringMacro(StockFile);
  vtkGetStringMacro(StockFile);
  ///@}
  ///@{
  /** After an update: parts split into members, the parts that kept their
   * own section, and the shells that kept their own form, to be moulded. */
  vtkGetMacro(SplitParts, int);
  vtkGetMacro(KeptSections, int);
  vtkGetMacro(MouldedParts, int);
  vtkGetMacro(UsedMillimetresPerUnit, double);
  ///@}
  ///@{
  /** Per-part targets that override Target: "seat=wood,leg_0=metal" (names or ids). */
  vtkSetStringMacro(PartTargets);
  vtkGetStringMacro(PartTargets);
  ///@}
  ///@{
  /** Labels from every congruence representative instead of the 80 candidates. */
  vtkSetMacro(UseAllParts, bool);
  vtkGetMacro(UseAllParts, bool);
  vtkBooleanMacro(UseAllParts, bool);
  ///@}
  ///@{
  /** Add the area-ratio similarity: parts keep their compactness (cabinets). */
  vtkSetMacro(Compact, bool);
  vtkGetMacro(Compact, bool);
  vtkBooleanMacro(Compact, bool);
  ///@}
  ///@{
  /** Learn from a random subset of this many database models (0: all). */
  vtkSetClampMacro(SubsetSize, int, 0, 1000000);
  vtkGetMacro(SubsetSize, int);
  ///@}
  ///@{
  /** Seed of the random subset. */
  vtkSetMacro(SubsetSeed, int);
  vtkGetMacro(SubsetSeed, int);
  ///@}
  ///@{
  /** Learn only from these categories ("chair,bed"); empty: all. */
  vtkSetStringMacro(Categories);
  vtkGetStringMacro(Categories);
  ///@}
  ///@{
  /** Weight alpha of the contact term (default 0.1). */
  vtkSetClampMacro(Alpha, double, 0.0, 100.0);
  vtkGetMacro(Alpha, double);
  ///@}
  ///@{
  /** Weight beta of the repetition term (default 20). */
  vtkSetClampMacro(Beta, double, 0.0, 1000.0);
  vtkGetMacro(Beta, double);
  ///@}
  ///@{
  /** sigma_b of rho_obb (default 0.1). */
  vtkSetClampMacro(SigmaObb, double, 1e-6, 10.0);
  vtkGetMacro(SigmaObb, double);
  ///@}
  ///@{
  /** sigma_r of rho_area, with Compact (default 0.1). */
  vtkSetClampMacro(SigmaAreaRatio, double, 1e-6, 10.0);
  vtkGetMacro(SigmaAreaRatio, double);
  ///@}
  ///@{
  /** Least-squares contact solves at most (default 5; the paper solves once). */
  vtkSetClampMacro(RestoreIterations, int, 1, 100);
  vtkGetMacro(RestoreIterations, int);
  ///@}
  ///@{
  /** Let parts stretch along their longest axis to reach their neighbours (default on). */
  vtkSetMacro(StretchToContacts, bool);
  vtkGetMacro(StretchToContacts, bool);
  vtkBooleanMacro(StretchToContacts, bool);
  ///@}
  ///@{
  /** Iterations of belief propagation at most (default 200). */
  vtkSetClampMacro(MaxIterations, int, 1, 100000);
  vtkGetMacro(MaxIterations, int);
  ///@}
  ///@{
  /** Message damping (default 0.5). */
  vtkSetClampMacro(Damping, double, 0.0, 0.95);
  vtkGetMacro(Damping, double);
  ///@}

protected:
  vtkMesh2FabReform();
  ~vtkMesh2FabReform() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Target = FLIP;
  int Fit = FIT_DESIGN;
  double MillimetresPerUnit = 0.0;
  bool SplitMembers = true;
  bool CutOutlines = true;
  double MouldedShellDistance = 0.03;
  bool ContactNormals = true;
  double NormalWeight = 4.0;
  bool KeepFloor = true;
  double FootAnchorWeight = 0.25;
  char* StockFile = nullptr;
  int SplitParts = 0;
  int KeptSections = 0;
  int MouldedParts = 0;
  double UsedMillimetresPerUnit = 1000.0;
  char* PartTargets = nullptr;
  bool UseAllParts = false;
  bool Compact = false;
  int SubsetSize = 0;
  int SubsetSeed = 0;
  char* Categories = nullptr;
  double Alpha = 0.1;
  double Beta = 20.0;
  double SigmaObb = 0.1;
  double SigmaAreaRatio = 0.1;
  int RestoreIterations = 5;
  bool StretchToContacts = true;
  int MaxIterations = 200;
  double Damping = 0.5;

private:
  vtkMesh2FabReform(const vtkMesh2FabReform&) = delete;
  void operator=(const vtkMesh2FabReform&) = delete;
};

#endif
