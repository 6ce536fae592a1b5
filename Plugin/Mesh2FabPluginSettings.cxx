#include "Mesh2FabPluginSettings.h"

#include "vtkSMSettings.h"

void mesh2fabPluginSettings()
{
  // Below the user's settings (priority 1) and the site's.
  static const char* const colourMaps = R"json({"array_lookup_tables":{"Material":{"PVLookupTable":{"IndexedLookup":1,"AnnotationsInitialized":1,"Annotations":["0","unknown","1","wood","2","metal"],"IndexedColors":[0.75,0.75,0.75,0.72,0.53,0.3,0.5,0.56,0.63]}},"PartMaterial":{"PVLookupTable":{"IndexedLookup":1,"AnnotationsInitialized":1,"Annotations":["0","unknown","1","wood","2","metal"],"IndexedColors":[0.75,0.75,0.75,0.72,0.53,0.3,0.5,0.56,0.63]}},"JointType":{"PVLookupTable":{"IndexedLookup":1,"AnnotationsInitialized":1,"Annotations":["mortise_and_tenon","mortise_and_tenon","dowel","dowel","dovetail","dovetail","finger_joint","finger_joint","half_lap","half_lap","cam_lock","cam_lock","screw","screw","hinge","hinge","bracket","bracket","bolt","bolt","weld","weld","rivet","rivet","none","none"],"IndexedColors":[0.89,0.47,0.2,0.95,0.75,0.3,0.65,0.4,0.15,0.8,0.6,0.45,0.55,0.35,0.1,0.6,0.3,0.55,0.2,0.45,0.75,0.4,0.7,0.85,0.45,0.55,0.65,0.15,0.25,0.55,0.85,0.15,0.15,0.5,0.5,0.5,0.8,0.8,0.8]}},"GraphEdgeKind":{"PVLookupTable":{"IndexedLookup":1,"AnnotationsInitialized":1,"Annotations":["0","contact","1","repetition","2","broken by the angle stage"],"IndexedColors":[0.2,0.35,0.8,0.85,0.2,0.2,0.95,0.6,0.1]}}}})json";
  vtkSMSettings::GetInstance()->AddCollectionFromString(colourMaps, 0.1);
}
