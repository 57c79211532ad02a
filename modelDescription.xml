<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="EcoWalkerPlant" guid="{1a99f5c5-5c21-003e-afb3-f9c8e1c46528}" description="EcoWalker planar biped with spring-tendon ankles: multibody dynamics, springs, stops, ground contact, motors. It starts in the pose of its start.* parameters (by default the configuration&apos;s documented start)." generationTool="ecowalker 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="EcoWalkerPlant" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="deg">
      <BaseUnit rad="1" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N/mm">
      <BaseUnit kg="1" s="-2" factor="1000"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.mm/deg">
      <BaseUnit kg="1" m="2" s="-2" rad="-1" factor="0.05729577951308232"/>
    </Unit>
    <Unit name="N.m/A">
      <BaseUnit kg="1" m="2" s="-2" A="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that failed, and why"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logInitialization" description="What initialisation set up: the configuration, the parameters changed from it, the physics step or sample period (with debug logging on)"/>
    <Category name="logAll" description="Everything else (with debug logging on)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="configuration" valueReference="1" description="Paper configuration the other parameters start from (1 = gas-sol, 2 = sol, 3 = gas); a parameter set explicitly keeps its value." causality="parameter" variability="fixed">
      <Integer start="1" min="1" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="body.ankle_height_m" valueReference="1000" description="Ankle axis above the sole (derived: foot height 1 unit = 27.5 mm). Source: derived." causality="parameter" variability="fixed">
      <Real unit="m" start="0.0275" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="body.ankle_to_toe_joint_m" valueReference="1001" description="Ankle to toe joint along the sole: the 72 mm rear foot (the derived 96 mm foot less the paper&apos;s 24 mm toe) less the heel&apos;s lever (assumed, calibrated). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real unit="m" start="0.024" min="0.001" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="body.boom_friction_x_ns_per_m" valueReference="1002" description="Viscous friction of the boom&apos;s fore-aft slider (assumed). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.boom_friction_z_ns_per_m" valueReference="1003" description="Viscous friction of the boom&apos;s vertical guide (assumed). Source: assumed." causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.boom_mass_x_kg" valueReference="1004" description="Boom mass that moves with the trunk fore-aft (assumed; its weight is taken as counterbalanced). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real unit="kg" start="3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.boom_mass_z_kg" valueReference="1005" description="Boom mass that moves with the trunk up-down (assumed; weight counterbalanced). Source: assumed." causality="parameter" variability="fixed">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.foot_mass_kg" valueReference="1006" description="Foot mass including the toe segment, each leg (derived: 1 foot unit). Source: derived." causality="parameter" variability="fixed">
      <Real unit="kg" start="0.0784" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <ScalarVariable name="body.gravity_mps2" valueReference="1007" description="Gravitational acceleration (paper: 9.81). Source: paper." causality="parameter" variability="fixed">
      <Real unit="m/s2" start="9.81" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="body.gyration_ratio" valueReference="1008" description="Radius of gyration about the centre of mass, as a fraction of segment length (assumed uniform rod: 1/sqrt(12)). Source: assumed." causality="parameter" variability="fixed">
      <Real start="0.2887" min="0.01" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="body.heel_behind_ankle_m" valueReference="1009" description="Heel contact point behind the ankle, along the sole: the paper&apos;s l_heel = 48 mm read as the heel&apos;s lever (assumed, calibrated between 24 and 48 mm; docs/calibration.md). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real unit="m" start="0.048" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="body.shank_com_fraction" valueReference="1010" description="Shank centre of mass as a fraction of its length from the knee (assumed, calibrated; 0.5 = uniform). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real start="0.4733" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="body.shank_length_m" valueReference="1011" description="Knee to ankle (paper). Source: paper." causality="parameter" variability="fixed">
      <Real unit="m" start="0.16" min="0.01" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="body.shank_mass_kg" valueReference="1012" description="Shank mass, each leg (derived: 1.76 foot units; minus 0.085 kg without one tendon set, assumed). Source: assumed." causality="parameter" variability="fixed">
      <Real unit="kg" start="0.138" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <ScalarVariable name="body.sole_radius_m" valueReference="1013" description="Radius of a rocker sole: a circular arc through the heel and the toe joint, bulging below them; its lowest point is the foot&apos;s contact from the heel to the toe joint (assumed; the paper gives the foot&apos;s lengths, not its shape; 0 = flat; fitted by the rocker searches of docs/calibration.md). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real unit="m" start="0.10274" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="body.thigh_com_fraction" valueReference="1014" description="Thigh centre of mass as a fraction of its length from the hip (assumed; 0.5 = uniform; the knee motor of a SOLO-style leg sits near the hip, which moves it up). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real start="0.35893" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="body.thigh_length_m" valueReference="1015" description="Hip to knee (paper). Source: paper." causality="parameter" variability="fixed">
      <Real unit="m" start="0.16" min="0.01" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="body.thigh_mass_kg" valueReference="1016" description="Thigh mass, each leg (derived: 6.68 foot units; carries the knee motor). Source: derived." causality="parameter" variability="fixed">
      <Real unit="kg" start="0.524" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <ScalarVariable name="body.toe_length_m" valueReference="1017" description="Toe joint to toe tip (paper: l_toe). Source: paper." causality="parameter" variability="fixed">
      <Real unit="m" start="0.024" min="0.001" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="body.toe_mass_fraction" valueReference="1018" description="Share of the foot mass in the toe segment (assumed). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real start="0.1905" min="0.01" max="0.99"/>
    </ScalarVariable>
    <ScalarVariable name="body.trunk_length_m" valueReference="1019" description="Trunk length, hip to top (derived: 5.09 foot heights). Drawing only: trunk rotation is locked. Source: derived." causality="parameter" variability="fixed">
      <Real unit="m" start="0.14" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <ScalarVariable name="body.trunk_mass_kg" valueReference="1020" description="Trunk mass (derived: 9.42 foot units of 0.07845 kg). Source: derived." causality="parameter" variability="fixed">
      <Real unit="kg" start="0.739" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <ScalarVariable name="body.trunk_pitch_deg" valueReference="1021" description="Pitch at which the boom locks the trunk, positive leaning forward (assumed; the hip angle is measured against the trunk axis, so this rotates the whole leg pattern). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real unit="deg" start="-6.1453" min="-45" max="45"/>
    </ScalarVariable>
    <ScalarVariable name="springs.gas_rest_ankle_deg" valueReference="1022" description="Ankle angle at which GAS is at rest with the knee at `gas_rest_knee_deg` (paper). Source: paper." causality="parameter" variability="fixed">
      <Real unit="deg" start="-22" min="-90" max="90"/>
    </ScalarVariable>
    <ScalarVariable name="springs.gas_rest_knee_deg" valueReference="1023" description="Knee angle at which GAS is at rest with the ankle at `gas_rest_ankle_deg` (assumed, calibrated; 0 = straight knee). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real unit="deg" start="3.5904" min="-10" max="150"/>
    </ScalarVariable>
    <ScalarVariable name="springs.k_gas_n_per_mm" valueReference="1024" description="Gastrocnemius spring stiffness (paper, Table II). Source: paper." causality="parameter" variability="fixed">
      <Real unit="N/mm" start="1.4" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="springs.k_sol_n_per_mm" valueReference="1025" description="Soleus spring stiffness (paper, Table II). Source: paper." causality="parameter" variability="fixed">
      <Real unit="N/mm" start="4.5" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="springs.k_toe_nmm_per_deg" valueReference="1026" description="Rotational toe spring stiffness (paper). Source: paper." causality="parameter" variability="fixed">
      <Real unit="N.mm/deg" start="8.04" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="springs.k_toe_tendon_n_per_mm" valueReference="1027" description="Toe tendon stiffness (paper: 60 N/mm, no spring). Source: paper." causality="parameter" variability="fixed">
      <Real unit="N/mm" start="60" min="0" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="springs.k_vas_n_per_mm" valueReference="1028" description="Vasti spring stiffness (paper). Source: paper." causality="parameter" variability="fixed">
      <Real unit="N/mm" start="2.16" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="springs.r_gas_ankle_m" valueReference="1029" description="GAS pulley radius at the ankle (paper). Source: paper." causality="parameter" variability="fixed">
      <Real unit="m" start="0.013" min="0" max="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="springs.r_gas_knee_m" valueReference="1030" description="GAS pulley radius at the knee (paper). Source: paper." causality="parameter" variability="fixed">
      <Real unit="m" start="0.013" min="0" max="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="springs.r_sol_m" valueReference="1031" description="SOL pulley radius at the ankle (paper). Source: paper." causality="parameter" variability="fixed">
      <Real unit="m" start="0.013" min="0" max="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="springs.r_vas_m" valueReference="1032" description="VAS pulley radius (paper). Source: paper." causality="parameter" variability="fixed">
      <Real unit="m" start="0.012" min="0" max="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="springs.sol_rest_ankle_deg" valueReference="1033" description="Ankle angle from which SOL is stretched (paper: max plantarflexion). Source: paper." causality="parameter" variability="fixed">
      <Real unit="deg" start="-22" min="-90" max="90"/>
    </ScalarVariable>
    <ScalarVariable name="springs.toe_spring_rest_deg" valueReference="1034" description="Toe angle from which the toe spring is loaded (paper: 15 deg). Source: paper." causality="parameter" variability="fixed">
      <Real unit="deg" start="15" min="-45" max="90"/>
    </ScalarVariable>
    <ScalarVariable name="springs.toe_tendon_r_ankle_m" valueReference="1035" description="Toe tendon effective radius at the ankle, which it crosses on the way from thigh to toe (assumed; dorsiflexion slackens it, so it lifts the foot in swing). 0 = routed through the axis. Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real unit="m" start="0.010947" min="0" max="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="springs.toe_tendon_r_knee_m" valueReference="1036" description="Toe tendon effective radius at the knee (assumed). Source: assumed." causality="parameter" variability="fixed">
      <Real unit="m" start="0.012" min="0" max="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="springs.toe_tendon_r_toe_m" valueReference="1037" description="Toe tendon effective radius at the toe joint (assumed). Source: assumed." causality="parameter" variability="fixed">
      <Real unit="m" start="0.012" min="0" max="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="springs.toe_tendon_slack_knee_deg" valueReference="1038" description="Knee flexion beyond which the toe tendon tightens with the ankle at 0 and the toe on its lower stop, where it rests in swing (paper: 20 deg). Source: paper." causality="parameter" variability="fixed">
      <Real unit="deg" start="20" min="-10" max="150"/>
    </ScalarVariable>
    <ScalarVariable name="springs.vas_rest_knee_deg" valueReference="1039" description="Knee angle from which VAS is stretched (paper: 0, straight). Source: paper." causality="parameter" variability="fixed">
      <Real unit="deg" start="0" min="-10" max="150"/>
    </ScalarVariable>
    <ScalarVariable name="stops.actuated_joint_damping_nms_per_rad" valueReference="1040" description="Viscous joint friction of the hip and knee, joint side, including the transmission (assumed). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.027626" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="stops.ankle_damping_nms_per_rad" valueReference="1041" description="Viscous joint friction of the passive ankle, with the bearing and the tendons&apos; sliding (assumed, calibrated; it damps the unloaded foot&apos;s swing ringing). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.003476" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="stops.ankle_max_deg" valueReference="1042" description="Maximum dorsiflexion (paper: +15). Source: paper." causality="parameter" variability="fixed">
      <Real unit="deg" start="15" min="-180" max="180"/>
    </ScalarVariable>
    <ScalarVariable name="stops.ankle_min_deg" valueReference="1043" description="Maximum plantarflexion (paper: -22). Source: paper." causality="parameter" variability="fixed">
      <Real unit="deg" start="-22" min="-180" max="180"/>
    </ScalarVariable>
    <ScalarVariable name="stops.damping_nms_per_rad" valueReference="1044" description="Stop damping, active only while the stop is penetrated, never pulling (assumed). Source: assumed." causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="stops.hip_max_deg" valueReference="1045" description="Hip flexion limit (assumed). Source: assumed." causality="parameter" variability="fixed">
      <Real unit="deg" start="60" min="-180" max="180"/>
    </ScalarVariable>
    <ScalarVariable name="stops.hip_min_deg" valueReference="1046" description="Hip extension limit (assumed). Source: assumed." causality="parameter" variability="fixed">
      <Real unit="deg" start="-45" min="-180" max="180"/>
    </ScalarVariable>
    <ScalarVariable name="stops.knee_max_deg" valueReference="1047" description="Knee flexion limit (assumed). Source: assumed." causality="parameter" variability="fixed">
      <Real unit="deg" start="110" min="-180" max="180"/>
    </ScalarVariable>
    <ScalarVariable name="stops.knee_min_deg" valueReference="1048" description="Knee limit at full extension: a fitted value, not the straight knee (0), 5 deg, on the upper bound of the 0-5 deg box of the search that chose the defaults (docs/calibration.md). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real unit="deg" start="5" min="-180" max="180"/>
    </ScalarVariable>
    <ScalarVariable name="stops.stiffness_nm_per_rad" valueReference="1049" description="Stop stiffness (assumed). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real unit="N.m/rad" start="129.15" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="stops.toe_damping_nms_per_rad" valueReference="1050" description="Viscous joint friction of the passive toe (assumed). Source: assumed." causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.001" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="stops.toe_max_deg" valueReference="1051" description="Toe upper limit (paper: 45). Source: paper." causality="parameter" variability="fixed">
      <Real unit="deg" start="45" min="-180" max="180"/>
    </ScalarVariable>
    <ScalarVariable name="stops.toe_min_deg" valueReference="1052" description="Toe lower limit, where the unloaded toe rests and the toe tendon is mounted (assumed; 0 = in line with the foot). Source: assumed." causality="parameter" variability="fixed">
      <Real unit="deg" start="0" min="-180" max="180"/>
    </ScalarVariable>
    <ScalarVariable name="contact.damping_ns_per_m" valueReference="1053" description="Normal damping per contact point; the normal force is clipped at zero so it never pulls (assumed). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="63.366" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.friction_coefficient" valueReference="1054" description="Coulomb friction coefficient sole-belt (assumed: a rubber sole on a treadmill belt, 0.8; the model walks from 0.5 to 1.2, `ecowalker robustness`). Source: assumed." causality="parameter" variability="fixed">
      <Real start="0.8" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="contact.friction_regularisation_mps" valueReference="1055" description="Slip speed at which regularised friction reaches 71 % of its Coulomb value (assumed). Source: assumed." causality="parameter" variability="fixed">
      <Real unit="m/s" start="0.01" min="1e-6" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="contact.stiffness_n_per_m" valueReference="1056" description="Normal stiffness per contact point: sole and belt compliance (assumed). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real unit="N/m" start="10000" min="1" max="100000000"/>
    </ScalarVariable>
    <ScalarVariable name="motor.back_emf_limit" valueReference="1057" description="Limit the current by the voltage left over after back-EMF (derived from kt and the bus voltage). Source: derived." causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="motor.bus_voltage_v" valueReference="1058" description="Bus voltage (ODRI). Source: paper." causality="parameter" variability="fixed">
      <Real unit="V" start="24" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <ScalarVariable name="motor.current_limit_a" valueReference="1059" description="Current saturation of the driver (ODRI default). Source: paper." causality="parameter" variability="fixed">
      <Real unit="A" start="8" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <ScalarVariable name="motor.gear_ratio" valueReference="1060" description="Belt transmission ratio (paper). Source: paper." causality="parameter" variability="fixed">
      <Real start="9" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <ScalarVariable name="motor.phase_resistance_ohm" valueReference="1061" description="Phase resistance (ODRI). Source: paper." causality="parameter" variability="fixed">
      <Real unit="Ohm" start="0.2326" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <ScalarVariable name="motor.rotor_inertia_kgm2" valueReference="1062" description="Rotor inertia, motor side; reflected to the joint times gear_ratio squared (assumed). Source: assumed, calibrated." causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="3e-6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.standby_power_w" valueReference="1063" description="Standby power of the drivers and master board (paper: about 9 W). Source: paper." causality="parameter" variability="fixed">
      <Real unit="W" start="9" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_constant_nm_per_a" valueReference="1064" description="Motor torque constant, motor side (paper / ODRI). Source: paper." causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.025" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <ScalarVariable name="protocol.initial_ankle_deg" valueReference="1065" description="Ankle angle at the start, both legs (assumed start state). Source: assumed." causality="parameter" variability="fixed">
      <Real unit="deg" start="0" min="-90" max="90"/>
    </ScalarVariable>
    <ScalarVariable name="protocol.initial_clearance_m" valueReference="1066" description="Height of the lowest contact point above the ground at the start. Source: protocol." causality="parameter" variability="fixed">
      <Real unit="m" start="0.001" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="protocol.initial_speed_mps" valueReference="1067" description="Initial fore-aft trunk speed (assumed start state). Source: assumed." causality="parameter" variability="fixed">
      <Real unit="m/s" start="0" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="protocol.physics_dt_s" valueReference="1068" description="Physics step; the controller period must be a whole multiple of it (0.5 ms: halving it changes speed and CoT by under 1 %: docs/results.md). Source: protocol." causality="parameter" variability="fixed">
      <Real unit="s" start="0.0005" min="1e-6" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="start.left_hip_rad" valueReference="50" description="left hip angle at the start (the paper&apos;s signs); by default the configuration&apos;s documented start pose, the CPG&apos;s reference at its initial phase (as `ecowalker simulate` starts)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.6108652381980153" min="-3.141592653589793" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="start.left_knee_rad" valueReference="51" description="left knee angle at the start (the paper&apos;s signs); by default the configuration&apos;s documented start pose, the CPG&apos;s reference at its initial phase (as `ecowalker simulate` starts)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.08726646259971647" min="-3.141592653589793" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="start.right_hip_rad" valueReference="52" description="right hip angle at the start (the paper&apos;s signs); by default the configuration&apos;s documented start pose, the CPG&apos;s reference at its initial phase (as `ecowalker simulate` starts)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-0.3046528486648385" min="-3.141592653589793" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="start.right_knee_rad" valueReference="53" description="right knee angle at the start (the paper&apos;s signs); by default the configuration&apos;s documented start pose, the CPG&apos;s reference at its initial phase (as `ecowalker simulate` starts)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.08726646259971647" min="-3.141592653589793" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="left_hip_current_command_a" valueReference="10" description="left hip motor current command (saturated by the motor model)" causality="input" variability="continuous">
      <Real unit="A" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_knee_current_command_a" valueReference="11" description="left knee motor current command (saturated by the motor model)" causality="input" variability="continuous">
      <Real unit="A" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_hip_current_command_a" valueReference="12" description="right hip motor current command (saturated by the motor model)" causality="input" variability="continuous">
      <Real unit="A" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_knee_current_command_a" valueReference="13" description="right knee motor current command (saturated by the motor model)" causality="input" variability="continuous">
      <Real unit="A" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="belt_speed_mps" valueReference="14" description="Treadmill belt speed, backwards under the robot (0 = overground)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trunk_x_m" valueReference="100" description="Hip (trunk) position fore-aft, from the start" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trunk_z_m" valueReference="101" description="Hip (trunk) height above the ground" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trunk_vx_mps" valueReference="102" description="Trunk velocity fore-aft" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="trunk_vz_mps" valueReference="103" description="Trunk velocity up" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="left_hip_angle_rad" valueReference="104" description="left hip joint angle (sign conventions of docs/model.md)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="left_knee_angle_rad" valueReference="105" description="left knee joint angle (sign conventions of docs/model.md)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="left_ankle_angle_rad" valueReference="106" description="left ankle joint angle (sign conventions of docs/model.md)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="left_toe_angle_rad" valueReference="107" description="left toe joint angle (sign conventions of docs/model.md)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="left_hip_velocity_radps" valueReference="108" description="left hip joint angular velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="left_knee_velocity_radps" valueReference="109" description="left knee joint angular velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="left_ankle_velocity_radps" valueReference="110" description="left ankle joint angular velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="left_toe_velocity_radps" valueReference="111" description="left toe joint angular velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="right_hip_angle_rad" valueReference="112" description="right hip joint angle (sign conventions of docs/model.md)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="right_knee_angle_rad" valueReference="113" description="right knee joint angle (sign conventions of docs/model.md)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="right_ankle_angle_rad" valueReference="114" description="right ankle joint angle (sign conventions of docs/model.md)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="right_toe_angle_rad" valueReference="115" description="right toe joint angle (sign conventions of docs/model.md)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="right_hip_velocity_radps" valueReference="116" description="right hip joint angular velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="right_knee_velocity_radps" valueReference="117" description="right knee joint angular velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="right_ankle_velocity_radps" valueReference="118" description="right ankle joint angular velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="right_toe_velocity_radps" valueReference="119" description="right toe joint angular velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="left_hip_current_a" valueReference="120" description="left hip motor current achieved (after saturation and the back-EMF limit)" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="left_hip_motor_torque_nm" valueReference="121" description="left hip motor torque at the joint" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="left_hip_electrical_power_w" valueReference="122" description="left hip motor electrical power (negative when regenerating)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="left_knee_current_a" valueReference="123" description="left knee motor current achieved (after saturation and the back-EMF limit)" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="left_knee_motor_torque_nm" valueReference="124" description="left knee motor torque at the joint" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="left_knee_electrical_power_w" valueReference="125" description="left knee motor electrical power (negative when regenerating)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="right_hip_current_a" valueReference="126" description="right hip motor current achieved (after saturation and the back-EMF limit)" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="right_hip_motor_torque_nm" valueReference="127" description="right hip motor torque at the joint" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="right_hip_electrical_power_w" valueReference="128" description="right hip motor electrical power (negative when regenerating)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="right_knee_current_a" valueReference="129" description="right knee motor current achieved (after saturation and the back-EMF limit)" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="right_knee_motor_torque_nm" valueReference="130" description="right knee motor torque at the joint" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="right_knee_electrical_power_w" valueReference="131" description="right knee motor electrical power (negative when regenerating)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="total_electrical_power_w" valueReference="132" description="Electrical power of all motors plus the drivers&apos; standby power" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="left_grf_x_n" valueReference="133" description="left foot ground reaction force, fore-aft" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="left_grf_z_n" valueReference="134" description="left foot ground reaction force, vertical" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="left_sol_force_n" valueReference="135" description="left SOL force (one-sided)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="left_gas_force_n" valueReference="136" description="left GAS force (one-sided)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="left_vas_force_n" valueReference="137" description="left VAS force (one-sided)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="left_toe_spring_torque_nm" valueReference="138" description="left toe spring torque (one-sided)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="left_toe_tendon_force_n" valueReference="139" description="left toe tendon force (one-sided)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="left_sol_energy_j" valueReference="140" description="left SOL stored energy" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="left_gas_energy_j" valueReference="141" description="left GAS stored energy" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="left_vas_energy_j" valueReference="142" description="left VAS stored energy" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="left_toe_spring_energy_j" valueReference="143" description="left toe spring stored energy" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="left_toe_tendon_energy_j" valueReference="144" description="left toe tendon stored energy" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="left_ankle_power_paper_w" valueReference="145" description="left ankle power by the paper&apos;s formula" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="left_ankle_power_spring_w" valueReference="146" description="left ankle power as SOL+GAS torque times ankle velocity" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="left_heel_z_m" valueReference="147" description="left heel height above the ground (negative: pressed into the sole)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="left_toe_joint_z_m" valueReference="148" description="left toe joint height above the ground (negative: pressed into the sole)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="left_toe_tip_z_m" valueReference="149" description="left toe tip height above the ground (negative: pressed into the sole)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="right_grf_x_n" valueReference="150" description="right foot ground reaction force, fore-aft" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="right_grf_z_n" valueReference="151" description="right foot ground reaction force, vertical" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="right_sol_force_n" valueReference="152" description="right SOL force (one-sided)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="right_gas_force_n" valueReference="153" description="right GAS force (one-sided)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="right_vas_force_n" valueReference="154" description="right VAS force (one-sided)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="right_toe_spring_torque_nm" valueReference="155" description="right toe spring torque (one-sided)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="right_toe_tendon_force_n" valueReference="156" description="right toe tendon force (one-sided)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="right_sol_energy_j" valueReference="157" description="right SOL stored energy" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="right_gas_energy_j" valueReference="158" description="right GAS stored energy" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="right_vas_energy_j" valueReference="159" description="right VAS stored energy" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="right_toe_spring_energy_j" valueReference="160" description="right toe spring stored energy" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="right_toe_tendon_energy_j" valueReference="161" description="right toe tendon stored energy" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="right_ankle_power_paper_w" valueReference="162" description="right ankle power by the paper&apos;s formula" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="right_ankle_power_spring_w" valueReference="163" description="right ankle power as SOL+GAS torque times ankle velocity" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="right_heel_z_m" valueReference="164" description="right heel height above the ground (negative: pressed into the sole)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="right_toe_joint_z_m" valueReference="165" description="right toe joint height above the ground (negative: pressed into the sole)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="right_toe_tip_z_m" valueReference="166" description="right toe tip height above the ground (negative: pressed into the sole)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="mechanical_energy_j" valueReference="167" description="Kinetic plus gravitational energy" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies="75"/>
      <Unknown index="101" dependencies="75"/>
      <Unknown index="102" dependencies="75"/>
      <Unknown index="103" dependencies="76"/>
      <Unknown index="104" dependencies="76"/>
      <Unknown index="105" dependencies="76"/>
      <Unknown index="106" dependencies="77"/>
      <Unknown index="107" dependencies="77"/>
      <Unknown index="108" dependencies="77"/>
      <Unknown index="109" dependencies="78"/>
      <Unknown index="110" dependencies="78"/>
      <Unknown index="111" dependencies="78"/>
      <Unknown index="112" dependencies="75 76 77 78"/>
      <Unknown index="113" dependencies="79"/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies="79"/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
