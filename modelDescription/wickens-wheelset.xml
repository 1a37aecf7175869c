<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wickens-wheelset" guid="{7dfc9915-255f-7ca3-329a-e5661c2f9c09}" description="Single wheelset elastically restrained to a track-fixed frame" author="railfmu" version="0.1.0" license="Apache-2.0" generationTool="railfmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="railfmu" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="mrad" factor="1000.0"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="N.m2">
      <BaseUnit kg="1" m="3" s="-2"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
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
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="mrad/s" factor="1000.0"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="the reason of every call that returns fmi2Discard or fmi2Error (always logged)"/>
    <Category name="logStatusWarning" description="the reason of every call that returns fmi2Warning (always logged)"/>
    <Category name="logEvents" description="instantiation, initialisation, termination, resets and FMU-state restores (on with loggingOn)"/>
    <Category name="logCalls" description="every call with its main arguments: the call trace (only when asked for by name, by logAll, or with no categories)"/>
    <Category name="logAll" description="every category at once"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="V" valueReference="0" causality="input" variability="continuous" description="forward speed (magnitude, within min and max), e.g. from a longitudinal train model; held over each step; the linear matrices are rebuilt when it changes, the nonlinear model keeps the wheelsets&apos; spin">
      <Real unit="m/s" displayUnit="km/h" min="0.1" max="500.0" start="30.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="track.y0" valueReference="1" causality="input" variability="continuous" description="lateral alignment of the track centreline under the leading wheelset; trailing wheelsets see it delayed by their distance">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="track.curvature" valueReference="2" causality="input" variability="continuous" description="track curvature, positive for a curve towards +y (left)">
      <Real unit="1/m" min="-0.1" max="0.1" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="track.cant" valueReference="3" causality="input" variability="continuous" description="track cant angle, positive raising the right (outer, for a left curve) rail">
      <Real unit="rad" displayUnit="mrad" min="-0.25" max="0.25" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="wheelset[1].steer_torque" valueReference="4" causality="input" variability="continuous" description="yaw torque applied to the wheelset (active steering), positive turning the front towards +y">
      <Real unit="N.m" displayUnit="kN.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="I" valueReference="5" causality="parameter" variability="fixed" description="wheelset yaw inertia I">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="700.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="Iy" valueReference="6" causality="parameter" variability="fixed" description="wheelset spin inertia Iy">
      <Real unit="kg.m2" min="0.0" max="10000000000.0" start="250.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="W" valueReference="7" causality="parameter" variability="fixed" description="axle load W">
      <Real unit="N" min="0.0" max="100000000.0" start="100600.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="cpsi" valueReference="8" causality="parameter" variability="fixed" description="yaw damping to the frame cψ">
      <Real unit="N.m.s/rad" min="0.0" max="100000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="cy" valueReference="9" causality="parameter" variability="fixed" description="lateral damping to the frame cy">
      <Real unit="N.s/m" min="0.0" max="100000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="delta0" valueReference="10" causality="parameter" variability="fixed" description="contact angle at central position δ0 (Fig 2.2 profile)">
      <Real unit="rad" min="-1.5" max="1.5" start="0.0493"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="epsilon" valueReference="11" causality="parameter" variability="fixed" description="contact angle parameter ε (Fig 2.2 profile)">
      <Real unit="1" min="-1000.0" max="1000.0" start="6.423"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="f11" valueReference="12" causality="parameter" variability="fixed" description="longitudinal creep coefficient f11">
      <Real unit="N" min="0.0" max="100000000000.0" start="8830000.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="f22" valueReference="13" causality="parameter" variability="fixed" description="lateral creep coefficient f22">
      <Real unit="N" min="0.0" max="100000000000.0" start="8060000.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="f23" valueReference="14" causality="parameter" variability="fixed" description="lateral/spin creep coefficient f23">
      <Real unit="N.m" min="-100000000000.0" max="100000000000.0" start="17700.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="f33" valueReference="15" causality="parameter" variability="fixed" description="spin creep coefficient f33 (chosen; unused by the linear model)">
      <Real unit="N.m2" min="0.0" max="100000000000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="kpsi" valueReference="16" causality="parameter" variability="fixed" description="yaw stiffness to the frame kψ">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="1000000.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="ky" valueReference="17" causality="parameter" variability="fixed" description="lateral stiffness to the frame ky">
      <Real unit="N/m" min="0.0" max="1000000000000000.0" start="230000.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="l" valueReference="18" causality="parameter" variability="fixed" description="half the distance between contact points l">
      <Real unit="m" min="0.001" max="10.0" start="0.7452"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="lambda" valueReference="19" causality="parameter" variability="fixed" description="conicity λ">
      <Real unit="1" min="-1000.0" max="1000.0" start="0.1143"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="m" valueReference="20" causality="parameter" variability="fixed" description="wheelset mass m">
      <Real unit="kg" min="0.001" max="10000000.0" start="1250.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="r0" valueReference="21" causality="parameter" variability="fixed" description="nominal rolling radius r0">
      <Real unit="m" min="0.001" max="10.0" start="0.45"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="wheelset[1].y_start" valueReference="22" causality="parameter" variability="fixed" description="initial value of wheelset[1].y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="wheelset[1].psi_start" valueReference="23" causality="parameter" variability="fixed" description="initial value of wheelset[1].psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="wheelset[1].y_rate_start" valueReference="24" causality="parameter" variability="fixed" description="initial rate of change of wheelset[1].y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="wheelset[1].psi_rate_start" valueReference="25" causality="parameter" variability="fixed" description="initial rate of change of wheelset[1].psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="wheelset[1].y" valueReference="26" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="wheelset[1].psi" valueReference="27" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="wheelset[1].y_rate" valueReference="28" causality="output" variability="continuous" description="rate of change of wheelset[1].y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="wheelset[1].psi_rate" valueReference="29" causality="output" variability="continuous" description="rate of change of wheelset[1].psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="wheelset[1].ay" valueReference="30" causality="output" variability="continuous" description="lateral acceleration of wheelset[1].y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="wheelset[1].left.Fx" valueReference="31" causality="output" variability="continuous" description="longitudinal creep force on the left wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="wheelset[1].left.Fy" valueReference="32" causality="output" variability="continuous" description="lateral creep force on the left wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="wheelset[1].right.Fx" valueReference="33" causality="output" variability="continuous" description="longitudinal creep force on the right wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="wheelset[1].right.Fy" valueReference="34" causality="output" variability="continuous" description="lateral creep force on the right wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="stability.margin" valueReference="35" causality="output" variability="continuous" description="real part of the least-damped eigenvalue of the linear vehicle at the current speed (&gt; 0: unstable)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="stability.frequency" valueReference="36" causality="output" variability="continuous" description="frequency of the least-damped eigenvalue at the current speed">
      <Real unit="Hz"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="33" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="34" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="35" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="36" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="37" dependencies="1" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
