<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="Mesh2FabPartReader" class="vtkMesh2FabPartReader" label="Mesh2Fab Part Reader">
      <Documentation long_help="Reads a multi-part furniture model." short_help="Read a multi-part model.">
        Reads a Wavefront OBJ (each o/g statement a part, named by it), a single PLY,
        STL or VTP mesh (parts by face connectivity unless it has a PartId cell
        array), or, through the FolderName form, a folder of per-part mesh files
        (each file one part named by its file name: the PartNet and IKEA layout;
        a mesh2fab-tags.json sidecar there tags the model, see ReadTags).
        The output carries the PartId cell array and the PartName field array.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The OBJ, PLY, STL or VTP file to read.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="SplitByConnectivity" command="SetSplitByConnectivity" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Where the file has no part structure (one OBJ group, no PartId), split it into parts by face connectivity.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="obj ply stl vtp" file_description="Mesh2Fab multi-part model"/>
        <ShowInMenu category="Mesh2Fab"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="Mesh2FabPartFolderReader" class="vtkMesh2FabPartReader" label="Mesh2Fab Part Folder Reader">
      <Documentation long_help="Reads a folder of per-part mesh files as one model." short_help="Read a folder of parts.">
        Reads every .obj, .ply, .stl and .vtp file of a folder (sorted by name), each
        file one part named by its file name without extension: the layout of
        PartNet and of the IKEA-Manuals-at-Work parts.
      </Documentation>
      <StringVectorProperty name="FolderName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Hints>
          <UseDirectoryName/>
        </Hints>
        <Documentation>The folder that holds one mesh file per part.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ReadTags" command="SetReadTags" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Apply the folder's mesh2fab-tags.json sidecar where it has one: every part's material, the category and the joint types (the model is analysed for the contacts the joints are on).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TagFileName" command="SetTagFileName" number_of_elements="1" default_values="" panel_visibility="advanced">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="json" file_description="Mesh2Fab tag file"/>
        </Hints>
        <Documentation>A tag file kept apart from the models, applied instead of the folder's own; empty: the folder's own.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Mesh2Fab"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="Mesh2FabFurnitureSource" class="vtkMesh2FabFurnitureSource" label="Mesh2Fab Furniture">
      <Documentation long_help="Procedural tagged furniture: the models of the example database." short_help="Generate tagged furniture.">
        Builds a chair, table, bed or cabinet, wooden, metal or mixed (a metal frame
        with wooden boards), the way such furniture is built: wooden legs, aprons,
        rails, slats and panels at right angles; metal tubes, bent frames, rods and
        sheet at free angles. The output is an analysed model tagged with
        PartMaterial, PartName, ModelCategory and a JointType on every contact;
        output 1 holds the contact and repetition graphs.
      </Documentation>
      <IntVectorProperty name="Category" command="SetCategory" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Chair"/>
          <Entry value="1" text="Table"/>
          <Entry value="2" text="Bed"/>
          <Entry value="3" text="Cabinet"/>
        </EnumerationDomain>
        <Documentation>The kind of furniture.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Style" command="SetStyle" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Wood"/>
          <Entry value="1" text="Metal"/>
          <Entry value="2" text="Mixed"/>
        </EnumerationDomain>
        <Documentation>Wooden, metal, or a metal frame with wooden boards.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <Documentation>Chooses the design and its dimensions: the same seed gives the same model.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TubeSegments" command="SetTubeSegments" number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="6" max="64"/>
        <Documentation>Sides around a round tube or rod.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Model" index="0"/>
      <OutputPort name="Graph" index="1"/>
      <Hints>
        <ShowInMenu category="Mesh2Fab"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="Mesh2FabDatabaseReader" class="vtkMesh2FabDatabaseReader" label="Mesh2Fab Database">
      <Documentation long_help="Reads a tagged Mesh2Fab database, the default one when no file is named." short_help="Read a tagged database.">
        Reads a .vtpc database of tagged models (one partitioned dataset per model),
        the examples that material suggestion, reform and joint inference learn from.
        With an empty file name it reads the default database installed with the
        plugin (or the one named by the MESH2FAB_DATABASE environment variable).
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" default_values="" animateable="0">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="vtpc" file_description="Mesh2Fab database"/>
        </Hints>
        <Documentation>The .vtpc database; leave empty for the default database.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Mesh2Fab"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="Mesh2FabPartAnalysis" class="vtkMesh2FabPartAnalysis" label="Mesh2Fab Part Analysis">
      <Documentation long_help="Stage 1: oriented boxes, thickness, contact and repetition graphs." short_help="Analyse the parts of a model.">
        Section 4.1 of Mesh2Fab: per part an oriented bounding box (PCA refined by
        rotating calipers), area ratio, voted thickness and shape class; over the
        model the contact graph (with contact points and angles) and the repetition
        graph. Output 0 is the model with the analysis arrays as field data; output 1
        the graphs as lines from part centres to contact points.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A multi-part model: polygons with a PartId cell array (parts by face connectivity where it is absent).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="ContactDistance" command="SetContactDistance" number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="0.2"/>
        <Documentation>Contact threshold d_c: parts closer than this fraction of the model's OBB diagonal touch.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ThicknessSamples" command="SetThicknessSamples" number_of_elements="1" default_values="1000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Number of surface samples whose rays vote for a part's thickness (1000 in the paper).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ThicknessBinWidth" command="SetThicknessBinWidth" number_of_elements="1" default_values="0.001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.00001" max="0.1"/>
        <Documentation>Width of a thickness vote bin, as a fraction of the model's OBB diagonal; the thickness is the mean distance in the bin with most votes.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RepetitionTolerance" command="SetRepetitionTolerance" number_of_elements="1" default_values="0.005" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.1"/>
        <Documentation>Two parts are congruent when, with their OBBs aligned, their RMS distance is below this fraction of the model's OBB diagonal.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MirroredRepetitions" command="SetMirroredRepetitions" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Count mirror images (a left and a right arm) as repetitions.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ElongationRatio" command="SetElongationRatio" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="20"/>
        <Documentation>A part whose longest OBB side is this many times its middle side is elongated (linear when its area ratio is near 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AngleNeighborhood" command="SetAngleNeighborhood" number_of_elements="1" default_values="0.05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="0.5"/>
        <Documentation>Radius, as a fraction of the model's OBB diagonal, of the samples whose dominant direction gives a curved part's direction at a contact.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="20140101" panel_visibility="advanced">
        <Documentation>Seed of the random surface sampling: the analysis is deterministic for a seed.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Model" index="0"/>
      <OutputPort name="Graph" index="1"/>
      <PropertyGroup label="Sampling and tolerances (section 4.1)" panel_visibility="advanced">
        <Property name="ThicknessSamples"/>
        <Property name="ThicknessBinWidth"/>
        <Property name="RepetitionTolerance"/>
        <Property name="MirroredRepetitions"/>
        <Property name="ElongationRatio"/>
        <Property name="AngleNeighborhood"/>
        <Property name="Seed"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mesh2Fab"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="Mesh2FabMaterialSuggestion" class="vtkMesh2FabMaterialSuggestion" label="Mesh2Fab Material Suggestion">
      <Documentation long_help="Stage 2: wood or metal for every part, learnt from a tagged database." short_help="Suggest part materials.">
        Appendix A of Mesh2Fab: each part gets wood or metal by loopy belief propagation
        over its shape similarity to the database's parts, the similarity of its contacts
        to the database's contacts (shape, barycentre distance, contact angle) and a term
        that gives congruent parts one material. Writes PartMaterial,
        PartMaterialConfidence and the per-triangle Material array. The default database
        is used when none is connected.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>An analysed model (the output of Mesh2Fab Part Analysis).</Documentation>
      </InputProperty>
      <InputProperty name="Database" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>A tagged database (Mesh2Fab Database); the default database when not connected.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Alpha" command="SetAlpha" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>Weight alpha of the contact term (equ:mat_all).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Beta" command="SetBeta" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Weight beta of the term that gives congruent parts one material.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SigmaObb" command="SetSigmaObb" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="1"/>
        <Documentation>sigma_b of the OBB similarity, on sides divided by the model's OBB diagonal.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SigmaAreaRatio" command="SetSigmaAreaRatio" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="1"/>
        <Documentation>sigma_r of the area-ratio similarity.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SigmaThickness" command="SetSigmaThickness" number_of_elements="1" default_values="0.02" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0001" max="1"/>
        <Documentation>sigma_t of the thickness similarity, on thickness divided by the model's OBB diagonal.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SigmaDistance" command="SetSigmaDistance" number_of_elements="1" default_values="0.2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="2"/>
        <Documentation>sigma_pr of the similarity of barycentre distances.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SigmaAngle" command="SetSigmaAngle" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="90"/>
        <Documentation>sigma_ca of the contact-angle similarity, degrees.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseContactTerm" command="SetUseContactTerm" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Use the pairwise contact term; off leaves the per-part term alone.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseAngleTerm" command="SetUseAngleTerm" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Use the contact-angle factor inside the contact term.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="FixedMaterials" command="SetFixedMaterials" number_of_elements="1" default_values="">
        <Documentation>Parts whose material you fix, as part=material pairs separated by commas (part names or ids; wood or metal), e.g. "seat=wood,0=metal". They keep it and act as evidence.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="UseInputMaterials" command="SetUseInputMaterials" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the known materials of the input (its PartMaterial) as evidence.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations" number_of_elements="1" default_values="200" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>Iterations of belief propagation at most.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Damping" command="SetDamping" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.95"/>
        <Documentation>Fraction of the previous message kept at each update.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxProduct" command="SetMaxProduct" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Max-product belief propagation instead of sum-product.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="CacheDirectory" command="SetCacheDirectory" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>Folder of the training cache; empty for the default (~/.cache/mesh2fab).</Documentation>
      </StringVectorProperty>
      <OutputPort name="Model" index="0"/>
      <OutputPort name="Graph" index="1"/>
      <PropertyGroup label="The paper's constants (equ:suggestion)" panel_visibility="advanced">
        <Property name="Alpha"/>
        <Property name="Beta"/>
        <Property name="SigmaObb"/>
        <Property name="SigmaAreaRatio"/>
        <Property name="SigmaThickness"/>
        <Property name="SigmaDistance"/>
        <Property name="SigmaAngle"/>
        <Property name="UseContactTerm"/>
        <Property name="UseAngleTerm"/>
      </PropertyGroup>
      <PropertyGroup label="Belief propagation" panel_visibility="advanced">
        <Property name="MaxIterations"/>
        <Property name="Damping"/>
        <Property name="MaxProduct"/>
        <Property name="CacheDirectory"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mesh2Fab"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="Mesh2FabReform" class="vtkMesh2FabReform" label="Mesh2Fab Reform">
      <Documentation long_help="Stage 3: every part replaced from the database for its target material, contacts restored." short_help="Reform for a target material.">
        Section 4.3 of Mesh2Fab: each part is replaced by the database part that loopy
        belief propagation chooses for its target material (shape, the database's contact
        pairs, one choice for congruent parts). With Fit "Design" (the default) each
        replacement takes the original part's size in every dimension its material does not
        define (a board's thickness, a tube's or bar's section stay the material's), in the
        orientation closest to the original surface, and parts of several members in one mesh
        are reformed member by member; Fit "Paper" aligns the boxes and scales along the
        longest axis only, as section 4.3 does. The parts are then moved back into contact by
        least squares. Output 0 is the reformed model, analysed anew, with PartSourceModel
        and PartSourcePart; output 1 its graphs. The default database is used when none is
        connected.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>An analysed model with materials (Mesh2Fab Material Suggestion, or a tagged model).</Documentation>
      </InputProperty>
      <InputProperty name="Database" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>A tagged database (Mesh2Fab Database); the default database when not connected.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Target" command="SetTarget" number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="As listed"/>
          <Entry value="1" text="To wood"/>
          <Entry value="2" text="To metal"/>
          <Entry value="3" text="Flip"/>
        </EnumerationDomain>
        <Documentation>The target material of the whole model: wood, metal, flip (wood to metal and metal to wood), or only the parts listed in PartTargets.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Fit" command="SetFit" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper"/>
          <Entry value="1" text="Design"/>
        </EnumerationDomain>
        <Documentation>Design: replacements fitted to the original parts, the material's sections kept. Paper: scaled along the longest axis only (section 4.3).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MillimetresPerUnit" command="SetMillimetresPerUnit" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="100000"/>
        <Documentation>Millimetres per model unit (1000 for metres, 10 for centimetres, 25.4 for inches); 0 detects it from the model's size.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SplitMembers" command="SetSplitMembers" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>With Design fitting, reform a part made of several members in one mesh (a side frame, a back of posts and slats) member by member.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CutOutlines" command="SetCutOutlines" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>With Design fitting, cut a board or sheet replacing a flat part to that part's outline (a round top stays round, a shaped back keeps its shape) where it is not a rectangle; off, it is the database part's rectangle.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MouldedShellDistance" command="SetMouldedShellDistance" number_of_elements="1" default_values="0.03">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>With Design fitting, a shell (a moulded seat) that no database part of its target material fits within this fraction of the model's size keeps its own form, to be moulded, with a warning; 0: always replaced.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ContactNormals" command="SetContactNormals" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>With Design fitting, restore contacts on a board's face between the two surfaces that face each other across the contact, so that a part sunk into another is pushed back out; off, between the parts' nearest points, as the paper.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NormalWeight" command="SetNormalWeight" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>With ContactNormals, the weight of a contact's offset along its normal, against 1 across it.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="KeepFloor" command="SetKeepFloor" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the parts that stand on the floor there (the floor is one more contact of the contact solves); off, only the parts' contacts, as the paper.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FootAnchorWeight" command="SetFootAnchorWeight" number_of_elements="1" default_values="0.25" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>With KeepFloor, the weight (1 for a contact) that keeps a standing leg's foot where the original's stood across the floor; 0: free to slide.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="StockFile" command="SetStockFile" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>A stock table (JSON, the form of Data/stock.json); empty: the project's.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="PartTargets" command="SetPartTargets" number_of_elements="1" default_values="">
        <Documentation>Per-part targets that override Target, as part=material pairs separated by commas (part names or ids; wood or metal).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="UseAllParts" command="SetUseAllParts" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Choose among every distinct database part instead of the 80 clustered candidates (slower, more variety).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Compact" command="SetCompact" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Add the area-ratio similarity, so that parts keep their compactness (as for cabinets).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SubsetSize" command="SetSubsetSize" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Learn from a random subset of this many database models (0: all), for variations.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SubsetSeed" command="SetSubsetSeed" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <Documentation>Seed of the random subset.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="Categories" command="SetCategories" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>Learn only from these database categories, separated by commas (chair, table, bed, cabinet); empty: all.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Alpha" command="SetAlpha" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>Weight alpha of the contact term (equ:reform_all).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Beta" command="SetBeta" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Weight beta of the term that gives congruent parts one replacement.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SigmaObb" command="SetSigmaObb" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="1"/>
        <Documentation>sigma_b of the OBB similarity.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SigmaAreaRatio" command="SetSigmaAreaRatio" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="1"/>
        <Documentation>sigma_r of the area-ratio similarity (with Compact).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RestoreIterations" command="SetRestoreIterations" number_of_elements="1" default_values="5" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="50"/>
        <Documentation>Least-squares contact solves at most, each with the foot points recomputed (the paper solves once).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StretchToContacts" command="SetStretchToContacts" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Let each replacement also stretch along its longest axis to reach its neighbours.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations" number_of_elements="1" default_values="200" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>Iterations of belief propagation at most.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Damping" command="SetDamping" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.95"/>
        <Documentation>Fraction of the previous message kept at each update.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="CacheDirectory" command="SetCacheDirectory" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>Folder of the training cache; empty for the default (~/.cache/mesh2fab).</Documentation>
      </StringVectorProperty>
      <OutputPort name="Model" index="0"/>
      <OutputPort name="Graph" index="1"/>
      <PropertyGroup label="The paper's constants (equ:reform)" panel_visibility="advanced">
        <Property name="Alpha"/>
        <Property name="Beta"/>
        <Property name="SigmaObb"/>
        <Property name="SigmaAreaRatio"/>
      </PropertyGroup>
      <PropertyGroup label="Contacts, floor and shells (beyond the paper)">
        <Property name="MouldedShellDistance"/>
        <Property name="ContactNormals"/>
        <Property name="NormalWeight"/>
        <Property name="KeepFloor"/>
        <Property name="FootAnchorWeight"/>
      </PropertyGroup>
      <PropertyGroup label="Candidates and solver" panel_visibility="advanced">
        <Property name="UseAllParts"/>
        <Property name="Compact"/>
        <Property name="SubsetSize"/>
        <Property name="SubsetSeed"/>
        <Property name="Categories"/>
        <Property name="RestoreIterations"/>
        <Property name="StretchToContacts"/>
        <Property name="MaxIterations"/>
        <Property name="Damping"/>
        <Property name="CacheDirectory"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mesh2Fab"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="Mesh2FabAngleOptimization" class="vtkMesh2FabAngleOptimization" label="Mesh2Fab Angle Optimization">
      <Documentation long_help="Stage 4: contact angles made feasible for the material; contacts may break and form." short_help="Optimize contact angles.">
        Section 4.4 of Mesh2Fab: contact angles between wooden parts (and between metal
        parts) are judged by the database's contact-angle histograms. Elongated parts
        with an infeasible contact slide along their neighbours, turn about the contact or
        let it go; every combination is solved and the best one that leaves no part hanging
        is applied. Writes ContactAngleFeasibility, ContactAngleBefore, ContactIsNew, and
        the contacts it broke (BrokenContactPair); the graph output shows them as edges of
        GraphEdgeKind 2. Colour the graph by ContactAngleFeasibility.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>An analysed model with materials (the output of Mesh2Fab Reform or Material Suggestion).</Documentation>
      </InputProperty>
      <InputProperty name="Database" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>A tagged database (Mesh2Fab Database); the default database when not connected.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="FeasibilityThreshold" command="SetFeasibilityThreshold" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>A contact whose angle's histogram value (the highest bin being 1) is below this is infeasible.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UpAxis" command="SetUpAxis" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="+X"/>
          <Entry value="2" text="+Y"/>
          <Entry value="3" text="+Z"/>
          <Entry value="4" text="-X"/>
          <Entry value="5" text="-Y"/>
          <Entry value="6" text="-Z"/>
        </EnumerationDomain>
        <Documentation>The up direction, for the ground: Automatic takes the model's ModelUpAxis, else the direction below which most parts stand on small feet.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxAssignments" command="SetMaxAssignments" number_of_elements="1" default_values="512" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Slide/rotate/release assignments solved at most per group of interacting contacts: a group of no more is enumerated whole, a larger one searched locally (single changes from the best so far), with a warning.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LengthWeight" command="SetLengthWeight" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>w_l: how strongly rotating parts keep their length.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RepulsionWeight" command="SetRepulsionWeight" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>w_r: repulsion between parts that slide on the same two parts.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RepulsionSigma" command="SetRepulsionSigma" number_of_elements="1" default_values="0.05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="1"/>
        <Documentation>sigma of the repulsion, a fraction of the model's size.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FixGrounded" command="SetFixGrounded" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the parts that stand on the ground where they are (off: the ground is one more contact, a leg may turn on its foot).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TurnMidSpan" command="SetTurnMidSpan" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Let a part met by an infeasible contact in the middle of its span turn about it (off: only parts met at an end move, as in the paper).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PaperTargets" command="SetPaperTargets" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Ask an infeasible contact for the centre of the nearest feasible bin and every other contact for its own angle, as the paper (off: each contact is asked to lie within a range of feasible angles, FeasibleMargin inside its edges, and is free within it).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeasibleMargin" command="SetFeasibleMargin" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="45"/>
        <Documentation>Degrees inside the edges of a feasible range that a contact is asked for (without PaperTargets).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FeasibleGainOnly" command="SetFeasibleGainOnly" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Undo a result that leaves no fewer contacts infeasible than there were, which would change the design without making it more buildable (off: the paper's least objective is kept).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SawnKinkAngle" command="SetSawnKinkAngle" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="45"/>
        <Documentation>Wooden bars that meet end to end at an infeasible kink of at most this many degrees, in one plane (a bent back leg split into its members), become one part sawn from one board to their outline (0: off, as in the paper).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="JudgeLaps" command="SetJudgeLaps" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Judge the angle of laps too, as the paper does (off: two bars that meet along their sides, a slat on a rail, the bars of an X brace, a post beside a leg, are screwed, bolted or halved together at any angle, so their angle is feasible and free in the solve).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RetryMargin" command="SetRetryMargin" number_of_elements="1" default_values="6" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="45"/>
        <Documentation>Where contacts are left infeasible, run the stage again asking them this many degrees inside their ranges, and keep that answer where it leaves fewer infeasible and lifts no foot (at most FeasibleMargin: off).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="CacheDirectory" command="SetCacheDirectory" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>Folder of the training cache; empty for the default (~/.cache/mesh2fab).</Documentation>
      </StringVectorProperty>
      <OutputPort name="Model" index="0"/>
      <OutputPort name="Graph" index="1"/>
      <PropertyGroup label="The paper's constants (equ:angle_opt) and search" panel_visibility="advanced">
        <Property name="MaxAssignments"/>
        <Property name="LengthWeight"/>
        <Property name="RepulsionWeight"/>
        <Property name="RepulsionSigma"/>
        <Property name="FixGrounded"/>
        <Property name="TurnMidSpan"/>
        <Property name="PaperTargets"/>
        <Property name="FeasibleMargin"/>
        <Property name="FeasibleGainOnly"/>
        <Property name="SawnKinkAngle"/>
        <Property name="JudgeLaps"/>
        <Property name="RetryMargin"/>
        <Property name="CacheDirectory"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mesh2Fab"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="Mesh2FabJointInference" class="vtkMesh2FabJointInference" label="Mesh2Fab Joint Inference">
      <Documentation long_help="Stage 5: a joint type for every contact, with tenon and mortise parts." short_help="Infer joint types.">
        Section 4.5 of Mesh2Fab: each contact gets the joint type voted by its k nearest
        tagged joints in the database (materials, part boxes, barycentre distance, angles
        between the parts' principal directions). Writes JointType, JointConfidence,
        JointAmbiguous (the paper's dashed joints), and for mortise and tenon and dovetail
        joints JointTenonPart and JointMortisePart. Colour the graph output by JointType.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>An analysed model with materials (the output of Mesh2Fab Reform or Material Suggestion).</Documentation>
      </InputProperty>
      <InputProperty name="Database" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>A tagged database (Mesh2Fab Database); the default database when not connected.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Neighbours" command="SetNeighbours" number_of_elements="1" default_values="5" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>k of the k-nearest-neighbour vote.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AmbiguityRatio" command="SetAmbiguityRatio" number_of_elements="1" default_values="0.6" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>A joint is ambiguous when the runner-up type's vote is at least this share of the winner's.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SigmaObb" command="SetSigmaObb" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="1"/>
        <Documentation>sigma_b of the OBB similarity.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SigmaDistance" command="SetSigmaDistance" number_of_elements="1" default_values="0.2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="2"/>
        <Documentation>sigma_pr of the similarity of barycentre distances.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SigmaAxisAngles" command="SetSigmaAxisAngles" number_of_elements="1" default_values="360" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="10000"/>
        <Documentation>sigma_oa of the similarity of the 9 angles between the parts' principal directions, degrees.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SigmaEndness" command="SetSigmaEndness" number_of_elements="1" default_values="0.3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Beyond the paper: sigma of the similarity of whether the contact lies at each part's end or along it, which tells a butt from a lap, for contacts with a wooden part. 0 leaves it out, as the paper does.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="CacheDirectory" command="SetCacheDirectory" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>Folder of the training cache; empty for the default (~/.cache/mesh2fab).</Documentation>
      </StringVectorProperty>
      <OutputPort name="Model" index="0"/>
      <OutputPort name="Graph" index="1"/>
      <PropertyGroup label="The paper's constants (joint inference)" panel_visibility="advanced">
        <Property name="Neighbours"/>
        <Property name="AmbiguityRatio"/>
        <Property name="SigmaObb"/>
        <Property name="SigmaDistance"/>
        <Property name="SigmaAxisAngles"/>
        <Property name="CacheDirectory"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mesh2Fab"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="Mesh2FabJointForming" class="vtkMesh2FabJointForming" label="Mesh2Fab Joint Forming">
      <Documentation long_help="Stage 6: parts refined to hold their joints, joints cut into the meshes or marked." short_help="Refine parts, cut and mark joints.">
        Section 4.5 of Mesh2Fab. Where the parts of a tenon joint cannot hold it, their OBB sides
        closest to the current ones that can are found by quadratic programming (CGAL) and the
        parts scaled to them. Then every joint is formed by constructive solid geometry on the
        parts' closed meshes (CGAL corefinement): mortise and tenon, dovetails (through at a
        corner, sliding elsewhere), dowels (drilled into both parts and added as parts) and half
        laps, each with the fit clearance. Welds, bolts, screws and rivets are marked, not cut:
        the Markers output holds their seams and axes. Parts that are not closed solids are left
        as they are, with a warning naming them. PartFormed marks the parts that changed (1) or
        were added (2).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A model with joints (the output of Mesh2Fab Joint Inference).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Clearance" command="SetClearance" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="5"/>
        <Documentation>Fit clearance between tenon and mortise, in millimetres.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MillimetresPerUnit" command="SetMillimetresPerUnit" number_of_elements="1" default_values="1000">
        <DoubleRangeDomain name="range" min="0.001" max="100000"/>
        <Documentation>Millimetres per model unit: 1000 for a model in metres.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TenonThicknessFraction" command="SetTenonThicknessFraction" number_of_elements="1" default_values="0.3333333333333333" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>A tenon's thickness as a fraction of its part's thickness.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TenonWidthFraction" command="SetTenonWidthFraction" number_of_elements="1" default_values="0.6666666666666666" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>A tenon's width as a fraction of its part's width.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TenonDepthFraction" command="SetTenonDepthFraction" number_of_elements="1" default_values="0.6666666666666666" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>How far a tenon enters the mortise part, as a fraction of that part's depth along the tenon.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RefineParts" command="SetRefineParts" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Make the parts of tenon joints able to hold them (quadratic programming) before cutting.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="WallFraction" command="SetWallFraction" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.49"/>
        <Documentation>The wall left beside and beyond a tenon, as a fraction of the mortise part's depth.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TrimOverlaps" command="SetTrimOverlaps" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Trim touching parts that enter each other so that they butt before the joints are cut (the end part minus the other; the other notched where the end part passes through). Off: the paper's behaviour, parts left overlapping.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Model" index="0"/>
      <OutputPort name="Graph" index="1"/>
      <OutputPort name="Markers" index="2"/>
      <PropertyGroup label="Joint proportions and repairs" panel_visibility="advanced">
        <Property name="TenonThicknessFraction"/>
        <Property name="TenonWidthFraction"/>
        <Property name="TenonDepthFraction"/>
        <Property name="WallFraction"/>
        <Property name="RefineParts"/>
        <Property name="TrimOverlaps"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mesh2Fab"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="Mesh2FabFabricationSpecification" class="vtkMesh2FabFabricationSpecification" label="Mesh2Fab Fabrication Specification">
      <Documentation long_help="The cut list and the joint list: what a maker needs to build the model." short_help="Cut list and joint list.">
        Section 4.5 of Mesh2Fab, "Generating Fabrication Specifications". The cut list has one
        row per group of identical parts (a class of the repetition graph with one material):
        their names, how many, the material, the stock (bar, bent tube or rod, board, block) and
        length x width x thickness in the model's units and in millimetres. The joint list has
        one row per contact: the parts, the joint type, the tenon and mortise parts and the
        tenon's size. Both show in the spreadsheet view.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>An analysed model, best with joints (the output of Mesh2Fab Joint Inference).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MillimetresPerUnit" command="SetMillimetresPerUnit" number_of_elements="1" default_values="1000">
        <DoubleRangeDomain name="range" min="0.001" max="100000"/>
        <Documentation>Millimetres per model unit: 1000 for a model in metres, 10 in centimetres, 25.4 in inches.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TenonThicknessFraction" command="SetTenonThicknessFraction" number_of_elements="1" default_values="0.3333333333333333" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>A tenon's thickness as a fraction of its part's thickness.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TenonWidthFraction" command="SetTenonWidthFraction" number_of_elements="1" default_values="0.6666666666666666" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>A tenon's width as a fraction of its part's width.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TenonDepthFraction" command="SetTenonDepthFraction" number_of_elements="1" default_values="0.6666666666666666" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>How far a tenon enters the mortise part, as a fraction of that part's depth along the tenon.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="CutList" index="0"/>
      <OutputPort name="JointList" index="1"/>
      <PropertyGroup label="Joint proportions" panel_visibility="advanced">
        <Property name="TenonThicknessFraction"/>
        <Property name="TenonWidthFraction"/>
        <Property name="TenonDepthFraction"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mesh2Fab"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="Mesh2FabWorkshopPlan" class="vtkMesh2FabWorkshopPlan" label="Mesh2Fab Workshop Plan">
      <Documentation long_help="What to buy and how to cut it, what the model weighs and costs, and whether it stands." short_help="Stock, cutting layout, mass, cost and stability.">
        Every part is given the stock a maker buys for it from a catalogue (the project's
        Data/workshop.json, or CatalogueFile): a board the sheet good of the nearest thickness, a
        bar the smallest timber or steel section that covers it, a tube the nearest tube. Boards
        are packed on sheets with saw-through cuts, the kerf, an edge trim and the grain along the
        sheet; bars are cut from stock lengths by an exact bin packing. A part larger than any
        stock is flagged, with the joint that would split it. Output 0 is the cutting layout in
        millimetres (colour by PartId); outputs 1 to 3 are the tables of what to buy, of the parts
        (stock, mass, cost, place) and of stability (tipping angle, a sitter on the seat, a load on
        the edges of the top); output 4 is the assembly order (each part moved into place along a
        straight line, checked for collisions) and output 5 the exploded view.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A formed model (the output of Mesh2Fab Joint Forming), or any analysed model with materials.</Documentation>
      </InputProperty>
      <StringVectorProperty name="CatalogueFile" command="SetCatalogueFile" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>A catalogue of stock to buy, with sizes, densities and prices (JSON, the form of Data/workshop.json); empty: the project's.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="MillimetresPerUnit" command="SetMillimetresPerUnit" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="100000"/>
        <Documentation>Millimetres per model unit; 0 takes the design check's figure, else guesses from the model's size.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumTippingAngle" command="SetMinimumTippingAngle" number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0" max="90"/>
        <Documentation>A model that tips when tilted by less than this many degrees is unstable.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SitterForce" command="SetSitterForce" number_of_elements="1" default_values="1000" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100000"/>
        <Documentation>The sitter's weight on the centre of a seat, in newtons.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TopEdgeForce" command="SetTopEdgeForce" number_of_elements="1" default_values="500" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100000"/>
        <Documentation>The load on the edges and corners of a top, in newtons.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="CuttingLayout" index="0"/>
      <OutputPort name="Purchases" index="1"/>
      <OutputPort name="Parts" index="2"/>
      <OutputPort name="Stability" index="3"/>
      <OutputPort name="Assembly" index="4"/>
      <OutputPort name="ExplodedView" index="5"/>
      <PropertyGroup label="Load cases" panel_visibility="advanced">
        <Property name="SitterForce"/>
        <Property name="TopEdgeForce"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mesh2Fab"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="Mesh2FabDesignCheck" class="vtkMesh2FabDesignCheck" label="Mesh2Fab Design Check">
      <Documentation long_help="Does a stage's result keep the design of the original model, and can it be built?" short_help="Check a result against the original.">
        Measures a stage's output against the original model: the two-sided 95th-percentile
        surface distance over the model's size (hd95), the bounding box per axis, how far it
        reaches below the floor, parts that touch nothing, the exact overlap volume of touching
        parts, parts that are not closed solids, and sections that no stock of their material
        has. The figures are field data (Design*, PartSectionMm, PartStockForm, PartClosed,
        PartFloating, ContactInterference); each failed check is a warning.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A stage's output (Reform, Angle Optimization, Joint Forming...).</Documentation>
      </InputProperty>
      <InputProperty name="Original" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The original model, analysed (the output of Mesh2Fab Part Analysis).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="HD95Limit" command="SetHD95Limit" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Largest hd95, as a fraction of the original model's size.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BoxTolerance" command="SetBoxTolerance" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Largest change of the bounding box on any axis, as a fraction.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FloorTolerance" command="SetFloorTolerance" number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Largest depth below the original's floor, as a fraction of its height.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="InterferenceLimit" command="SetInterferenceLimit" number_of_elements="1" default_values="0.005">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Largest overlap of two touching parts, as a fraction of the smaller one's volume.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Interference" command="SetInterference" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Compute the exact overlap volumes (CGAL; the slowest check).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Samples" command="SetSamples" number_of_elements="1" default_values="4000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="10" max="1000000"/>
        <Documentation>Surface samples on each model for hd95.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MillimetresPerUnit" command="SetMillimetresPerUnit" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="100000"/>
        <Documentation>Millimetres per model unit for the stock check; 0 detects it from the size.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="StockFile" command="SetStockFile" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>A stock table (JSON, the form of Data/stock.json); empty: the project's.</Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Sampling" panel_visibility="advanced">
        <Property name="Samples"/>
        <Property name="Interference"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mesh2Fab"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="writers">
    <WriterProxy name="Mesh2FabFabricationWriter" class="vtkMesh2FabFabricationWriter" label="Mesh2Fab Fabrication Package">
      <Documentation long_help="Writes the fabrication package of a formed model into a folder: one STL per part (parts/), the model as one OBJ, the cut list and joint list (CSV), the workshop plan (what to buy, cutting diagrams, mass, cost, stability) and package.json, lengths in millimetres unless told otherwise." short_help="Write a fabrication package.">The name given is the package's folder (made if it does not exist). A folder that is not empty is refused unless Overwrite is on; the package is written whole or not at all.</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The package's folder.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Overwrite" command="SetOverwrite" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Replace the package in a folder that is not empty (other files in it are kept).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LengthUnit" command="SetLengthUnit" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Millimetres"/>
          <Entry value="1" text="Model units"/>
        </EnumerationDomain>
        <Documentation>The unit of the meshes' lengths; it is named in every STL header, the OBJ and package.json.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MillimetresPerUnit" command="SetMillimetresPerUnit" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Millimetres per model unit; 0 takes the design check's figure, else guesses from the model's size (metres, centimetres or millimetres).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Workshop" command="SetWorkshop" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Write workshop/: what to buy, the cutting diagrams (SVG, PDF, PNG), each part's stock, mass and cost, and the stability figures.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="CatalogueFile" command="SetCatalogueFile" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>The workshop's catalogue of stock (JSON, the form of Data/workshop.json); empty: the project's.</Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="m2fab" file_description="Mesh2Fab fabrication package (a folder)"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>