/**
 * @class   vtkMesh2FabAngleOptimization
 * @brief   Stage 4 of Mesh2Fab: contact angles made feasible for the material.
 *
 * Section 4.4 of "Mesh2Fab: Reforming Shapes for Material-specific
 * Fabrication". The contact angles of the input model (wood-wood and
 * metal-metal contacts) are judged by the database's contact-angle histograms;
 * each contact whose feasibility is below FeasibilityThreshold gets the nearest
 * feasible angle as target. Elongated parts, abstracted by segments, then slide
 * along their neighbours, turn about their contact points or let a contact go,
 * every combination being solved (Ceres) and the best one that leaves no part
 * hanging applied; the model is analysed again, so broken and new contacts
 * show. Contacts related by the repetition graph move alike.
 *
 * Input 0: an analysed model with materials (the output of Mesh2Fab Reform or
 * Material Suggestion). Input 1 (optional): the database; the default database
 * when it is not connected.
 *
 * Output 0: the model, parts moved, with ContactAngleFeasibility,
 * ContactAngleBefore, ContactIsNew, the Broken* arrays and ModelUpAxis.
 * Output 1: the contact graph, broken contacts as edges of GraphEdgeKind 2.
 */
#ifndef vtkMesh2FabAngleOptimization_h
#define vtkMesh2FabAngleOptimization_h

#include "mesh2fabFiltersModule.h" // For export macro
#include "vtkMesh2FabDatabaseStage.h"

class MESH2FABFILTERS_EXPORT vtkMesh2FabAngleOptimization : public vtkMesh2FabDatabaseStage
{
public:
  static vtkMesh2FabAngleOptimization* New();
  vtkTypeMacro(vtkMesh2FabAngleOptimization, vtkMesh2FabDatabaseStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum UpAxes
  {
    UP_AUTOMATIC = 0, // the model's ModelUpAxis where it has one, else detected
    UP_PLUS_X = 1,
    UP_PLUS_Y = 2,
    UP_PLUS_Z = 3,
    UP_MINUS_X = 4,
    UP_MINUS_Y = 5,
    UP_MINUS_Z = 6
  };

  ///@{
  /** A contact whose histogram value is below this is infeasible (default 0.2). */
  vtkSetClampMacro(FeasibilityThreshold, double, 0.0, 1.0);
  vtkGetMacro(FeasibilityThreshold, double);
  ///@}
  ///@{
  /** The up direction of the model, for the ground (default UP_AUTOMATIC). */
  vtkSetClampMacro(UpAxis, int, UP_AUTOMATIC, UP_MINUS_Z);
  vtkGetMacro(UpAxis, int);
  ///@}
  ///@{
  /** Slide/rotate/release assignments solved at most per group of interacting
   * contacts (default 512): a larger group is searched locally, not enumerated. */
  vtkSetClampMacro(MaxAssignments, int, 1, 1000000);
  vtkGetMacro(MaxAssignments, int);
  ///@}
  ///@{
  /** w_l, the length term of rotating parts (default 1). */
  vtkSetClampMacro(LengthWeight, double, 0.0, 1e6);
  vtkGetMacro(LengthWeight, double);
  ///@}
  ///@{
  /** w_r, the repulsion between parts sliding on the same pair (default 0.1). */
  vtkSetClampMacro(RepulsionWeight, double, 0.0, 1e6);
  vtkGetMacro(RepulsionWeight, double);
  ///@}
  ///@{
  /** sigma of the repulsion, a fraction of ModelScale (default 0.05). */
  vtkSetClampMacro(RepulsionSigma, double, 1e-6, 10.0);
  vtkGetMacro(RepulsionSigma, double);
  ///@}
  ///@{
  /**
   * Keep the parts that stand on the ground where they are (default off: the
   * ground is one more contact, and a leg may turn on its foot).
   */
  vtkSetMacro(FixGrounded, bool);
  vtkGetMacro(FixGrounded, bool);
  vtkBooleanMacro(FixGrounded, bool);
  ///@}
  ///@{
  /**
   * Let a part met by an infeasible contact in the middle of its span turn
   * about it (default on; off moves only parts met at an end, as the paper).
   */
  vtkSetMacro(TurnMidSpan, bool);
  vtkGetMacro(TurnMidSpan, bool);
  vtkBooleanMacro(TurnMidSpan, bool);
  ///@}
  ///@{
  /**
   * Ask each contact for the paper's target (an infeasible one the centre of
   * the nearest feasible bin, the others their own angle; default off: each
   * is asked to lie within a range of feasible angles, FeasibleMargin degrees
   * inside its edges, and is free within it).
   */
  vtkSetMacro(PaperTargets, bool);
  vtkGetMacro(PaperTargets, bool);
  vtkBooleanMacro(PaperTargets, bool);
  vtkSetClampMacro(FeasibleMargin, double, 0.0, 45.0);
  vtkGetMacro(FeasibleMargin, double);
  ///@}
  ///@{
  /**
   * Undo a result that leaves no fewer contacts infeasible than there were
   * (default on: it would change the design without making it more
   * buildable); off, the paper's least objective is kept.
   */
  vtkSetMacro(FeasibleGainOnly, bool);
  vtkGetMacro(FeasibleGainOnly, bool);
  vtkBooleanMacro(FeasibleGainOnly, bool);
  ///@}
  ///@{
  /**
   * Wooden linear parts that meet end to end at an infeasible kink of at
   * most this many degrees, in one plane (a bent back leg split into its
   * members), are made one part, sawn from one board to their outline
   * (default 20; 0: off, as in the paper).
   */
  vtkSetClampMacro(SawnKinkAngle, double, 0.0, 45.0);
  vtkGetMacro(SawnKinkAngle, double);
  ///@}
  ///@{
  /**
   * Judge the angle of laps too, as the paper does (default off: two linear
   * parts that meet along their sides, a slat on a rail, the bars of an X
   * brace, a post beside a leg, are screwed, bolted or halved together at
   * any angle, so their angle is feasible and free in the solve).
   */
  vtkSetMacro(JudgeLaps, bool);
  vtkGetMacro(JudgeLaps, bool);
  vtkBooleanMacro(JudgeLaps, bool);
  ///@}
  ///@{
  /**
   * Where contacts are left infeasible, run again asking them this many
   * degrees inside their ranges, and keep that answer where it leaves fewer
   * infeasible and lifts no foot (default 6; at most FeasibleMargin: off).
   */
  vtkSetClampMacro(RetryMargin, double, 0.0, 45.0);
  vtkGetMacro(RetryMargin, double);
  ///@}

  ///@{
  /** After an update: infeasible contacts before and after, assignments solved. */
  vtkGetMacro(InfeasibleBefore, int);
  vtkGetMacro(InfeasibleAfter, int);
  vtkGetMacro(AssignmentsSolved, int);
  vtkGetMacro(Truncated, bool);
  /** The solution found was undone, as it made no contact feasible (FeasibleGainOnly). */
  vtkGetMacro(Undone, bool);
  /**
   * The solution found was undone, as it left a part touching nothing or
   * carried one further than half the model's size (a warning names it).
   */
  vtkGetMacro(UndoneDetached, bool);
  /** Contacts sawn through (SawnKinkAngle), and the parts they made. */
  vtkGetMacro(SawnContacts, int);
  vtkGetMacro(SawnParts, int);
  /** The stage was run again with RetryMargin, and that answer kept. */
  vtkGetMacro(Retried, bool);
  vtkGetMacro(RetryKept, bool);
  ///@}

protected:
  vtkMesh2FabAngleOptimization();
  ~vtkMesh2FabAngleOptimization() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double FeasibilityThreshold = 0.2;
  int UpAxis = UP_AUTOMATIC;
  int MaxAssignments = 512;
  double LengthWeight = 1.0;
  double RepulsionWeight = 0.1;
  double RepulsionSigma = 0.05;
  bool FixGrounded = false;
  bool TurnMidSpan = true;
  bool PaperTargets = false;
  double FeasibleMargin = 2.0;
  bool FeasibleGainOnly = true;
  double SawnKinkAngle = 20.0;
  bool JudgeLaps = false;
  bool UndoneDetached = false;
  double RetryMargin = 6.0;
  int InfeasibleBefore = 0;
  int InfeasibleAfter = 0;
  int AssignmentsSolved = 0;
  bool Truncated = false;
  bool Undone = false;
  int SawnContacts = 0;
  int SawnParts = 0;
  bool Retried = false;
  bool RetryKept = false;

private:
  vtkMesh2FabAngleOptimization(const vtkMesh2FabAngleOptimization&) = delete;
  void operator=(const vtkMesh2FabAngleOptimization&) = delete;
};

#endif
