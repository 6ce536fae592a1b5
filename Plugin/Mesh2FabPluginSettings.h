// What the plugin sets up when ParaView loads it.
#ifndef Mesh2FabPluginSettings_h
#define Mesh2FabPluginSettings_h

// Categorical colour maps by array name, so that a stage's output coloured by
// Material (or PartMaterial) shows wood, metal and unknown each in its own
// colour with its name in the legend, the graph coloured by JointType each
// joint type, and by GraphEdgeKind its contacts, repetitions and the contacts
// the angle stage broke. They are settings of low priority: a colour map the user
// saved as the default for these arrays wins, and nothing is written to the
// user's settings.
void mesh2fabPluginSettings();

#endif
