<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wickens-three-axle" guid="{c0f6a065-909e-3938-500e-894a2373eb35}" description="Three-axle vehicle with single car body and inter-wheelset shear springs kyd, kt" author="railfmu" version="0.1.0" license="Apache-2.0" generationTool="railfmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="wheelset[2].steer_torque" valueReference="5" causality="input" variability="continuous" description="yaw torque applied to the wheelset (active steering), positive turning the front towards +y">
      <Real unit="N.m" displayUnit="kN.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="wheelset[3].steer_torque" valueReference="6" causality="input" variability="continuous" description="yaw torque applied to the wheelset (active steering), positive turning the front towards +y">
      <Real unit="N.m" displayUnit="kN.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="I" valueReference="7" causality="parameter" variability="fixed" description="wheelset yaw inertia I">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="700.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="Ixb" valueReference="8" causality="parameter" variability="fixed" description="car body roll inertia (the book&apos;s Ixc)">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="32400.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="Iy" valueReference="9" causality="parameter" variability="fixed" description="wheelset spin inertia Iy">
      <Real unit="kg.m2" min="0.0" max="10000000000.0" start="250.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="Izb" valueReference="10" causality="parameter" variability="fixed" description="car body yaw inertia Izb">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="269000.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="W" valueReference="11" causality="parameter" variability="fixed" description="axle load W">
      <Real unit="N" min="0.0" max="100000000.0" start="100600.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="cphi1" valueReference="12" causality="parameter" variability="fixed" description="roll damping, outer wheelsets cφ1">
      <Real unit="N.m.s/rad" min="0.0" max="100000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="cphi2" valueReference="13" causality="parameter" variability="fixed" description="roll damping, central wheelset cφ2">
      <Real unit="N.m.s/rad" min="0.0" max="100000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="cpsi1" valueReference="14" causality="parameter" variability="fixed" description="yaw damping, outer wheelsets cψ1">
      <Real unit="N.m.s/rad" min="0.0" max="100000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="cpsi2" valueReference="15" causality="parameter" variability="fixed" description="yaw damping, central wheelset cψ2">
      <Real unit="N.m.s/rad" min="0.0" max="100000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="ct" valueReference="16" causality="parameter" variability="fixed" description="shear damping between the outer wheelsets ct">
      <Real unit="N.s/m" min="0.0" max="100000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="cy1" valueReference="17" causality="parameter" variability="fixed" description="lateral damping, outer wheelsets cy1">
      <Real unit="N.s/m" min="0.0" max="100000000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="cy2" valueReference="18" causality="parameter" variability="fixed" description="lateral damping, central wheelset (the book&apos;s dy2)">
      <Real unit="N.s/m" min="0.0" max="100000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="cyd" valueReference="19" causality="parameter" variability="fixed" description="shear damping between adjacent wheelsets cyd">
      <Real unit="N.s/m" min="0.0" max="100000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="d1" valueReference="20" causality="parameter" variability="fixed" description="height of the outer lateral suspension below the body centre d1">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="d4" valueReference="21" causality="parameter" variability="fixed" description="height of the central lateral suspension below the body centre d4">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="delta0" valueReference="22" causality="parameter" variability="fixed" description="contact angle at central position δ0 (Fig 2.2 profile)">
      <Real unit="rad" min="-1.5" max="1.5" start="0.0493"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="epsilon" valueReference="23" causality="parameter" variability="fixed" description="contact angle parameter ε (Fig 2.2 profile)">
      <Real unit="1" min="-1000.0" max="1000.0" start="6.423"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="f11" valueReference="24" causality="parameter" variability="fixed" description="longitudinal creep coefficient f11">
      <Real unit="N" min="0.0" max="100000000000.0" start="8830000.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="f22" valueReference="25" causality="parameter" variability="fixed" description="lateral creep coefficient f22">
      <Real unit="N" min="0.0" max="100000000000.0" start="8060000.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="f23" valueReference="26" causality="parameter" variability="fixed" description="lateral/spin creep coefficient f23">
      <Real unit="N.m" min="-100000000000.0" max="100000000000.0" start="17700.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="f33" valueReference="27" causality="parameter" variability="fixed" description="spin creep coefficient f33 (not printed in the book; chosen; unused by the linear model)">
      <Real unit="N.m2" min="0.0" max="100000000000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="h1" valueReference="28" causality="calculatedParameter" variability="fixed" initial="calculated" description="position of the shear springs kyd from the outer wheelsets h1; calculated: hstar (follows the parameters it names; cannot be set)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="hstar" valueReference="29" causality="parameter" variability="fixed" description="half the distance between adjacent wheelsets h*">
      <Real unit="m" start="4.125"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="kphi1" valueReference="30" causality="parameter" variability="fixed" description="roll stiffness, outer wheelsets kφ1">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="1000000.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="kphi2" valueReference="31" causality="parameter" variability="fixed" description="roll stiffness, central wheelset kφ2">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="1000000.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="kpsi1" valueReference="32" causality="parameter" variability="fixed" description="yaw stiffness, outer wheelsets kψ1">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="kpsi2" valueReference="33" causality="parameter" variability="fixed" description="yaw stiffness, central wheelset kψ2">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="kt" valueReference="34" causality="parameter" variability="fixed" description="shear stiffness between the outer wheelsets kt">
      <Real unit="N/m" min="0.0" max="1000000000000000.0" start="200000.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="ky1" valueReference="35" causality="parameter" variability="fixed" description="lateral stiffness, outer wheelsets ky1">
      <Real unit="N/m" min="0.0" max="1000000000000000.0" start="230000.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="ky2" valueReference="36" causality="parameter" variability="fixed" description="lateral stiffness, central wheelset ky2">
      <Real unit="N/m" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="kyd" valueReference="37" causality="parameter" variability="fixed" description="shear stiffness between adjacent wheelsets kyd">
      <Real unit="N/m" min="0.0" max="1000000000000000.0" start="700000.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="l" valueReference="38" causality="parameter" variability="fixed" description="half the distance between contact points l">
      <Real unit="m" min="0.001" max="10.0" start="0.7452"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="lambda" valueReference="39" causality="parameter" variability="fixed" description="conicity λ (fitted to Table 7.2)">
      <Real unit="1" min="-1000.0" max="1000.0" start="0.1143"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="m" valueReference="40" causality="parameter" variability="fixed" description="wheelset mass m">
      <Real unit="kg" min="0.001" max="10000000.0" start="1250.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="mb" valueReference="41" causality="parameter" variability="fixed" description="car body mass (the book&apos;s mc)">
      <Real unit="kg" min="0.001" max="10000000.0" start="27000.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="r0" valueReference="42" causality="parameter" variability="fixed" description="nominal rolling radius r0">
      <Real unit="m" min="0.001" max="10.0" start="0.45"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="wheelset[1].y_start" valueReference="43" causality="parameter" variability="fixed" description="initial value of wheelset[1].y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="wheelset[1].psi_start" valueReference="44" causality="parameter" variability="fixed" description="initial value of wheelset[1].psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="wheelset[2].y_start" valueReference="45" causality="parameter" variability="fixed" description="initial value of wheelset[2].y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="wheelset[2].psi_start" valueReference="46" causality="parameter" variability="fixed" description="initial value of wheelset[2].psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="wheelset[3].y_start" valueReference="47" causality="parameter" variability="fixed" description="initial value of wheelset[3].y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="wheelset[3].psi_start" valueReference="48" causality="parameter" variability="fixed" description="initial value of wheelset[3].psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="body.y_start" valueReference="49" causality="parameter" variability="fixed" description="initial value of body.y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="body.phi_start" valueReference="50" causality="parameter" variability="fixed" description="initial value of body.phi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="body.psi_start" valueReference="51" causality="parameter" variability="fixed" description="initial value of body.psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="wheelset[1].y_rate_start" valueReference="52" causality="parameter" variability="fixed" description="initial rate of change of wheelset[1].y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="wheelset[1].psi_rate_start" valueReference="53" causality="parameter" variability="fixed" description="initial rate of change of wheelset[1].psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="wheelset[2].y_rate_start" valueReference="54" causality="parameter" variability="fixed" description="initial rate of change of wheelset[2].y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="wheelset[2].psi_rate_start" valueReference="55" causality="parameter" variability="fixed" description="initial rate of change of wheelset[2].psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="wheelset[3].y_rate_start" valueReference="56" causality="parameter" variability="fixed" description="initial rate of change of wheelset[3].y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="wheelset[3].psi_rate_start" valueReference="57" causality="parameter" variability="fixed" description="initial rate of change of wheelset[3].psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="body.y_rate_start" valueReference="58" causality="parameter" variability="fixed" description="initial rate of change of body.y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="body.phi_rate_start" valueReference="59" causality="parameter" variability="fixed" description="initial rate of change of body.phi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="body.psi_rate_start" valueReference="60" causality="parameter" variability="fixed" description="initial rate of change of body.psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="wheelset[1].y" valueReference="61" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="wheelset[1].psi" valueReference="62" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="wheelset[2].y" valueReference="63" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="wheelset[2].psi" valueReference="64" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="wheelset[3].y" valueReference="65" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="wheelset[3].psi" valueReference="66" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="body.y" valueReference="67" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="body.phi" valueReference="68" causality="output" variability="continuous" description="roll angle">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="body.psi" valueReference="69" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="wheelset[1].y_rate" valueReference="70" causality="output" variability="continuous" description="rate of change of wheelset[1].y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="wheelset[1].psi_rate" valueReference="71" causality="output" variability="continuous" description="rate of change of wheelset[1].psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="wheelset[2].y_rate" valueReference="72" causality="output" variability="continuous" description="rate of change of wheelset[2].y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="wheelset[2].psi_rate" valueReference="73" causality="output" variability="continuous" description="rate of change of wheelset[2].psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="wheelset[3].y_rate" valueReference="74" causality="output" variability="continuous" description="rate of change of wheelset[3].y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="wheelset[3].psi_rate" valueReference="75" causality="output" variability="continuous" description="rate of change of wheelset[3].psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="body.y_rate" valueReference="76" causality="output" variability="continuous" description="rate of change of body.y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="body.phi_rate" valueReference="77" causality="output" variability="continuous" description="rate of change of body.phi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="body.psi_rate" valueReference="78" causality="output" variability="continuous" description="rate of change of body.psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="wheelset[1].ay" valueReference="79" causality="output" variability="continuous" description="lateral acceleration of wheelset[1].y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="wheelset[2].ay" valueReference="80" causality="output" variability="continuous" description="lateral acceleration of wheelset[2].y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="wheelset[3].ay" valueReference="81" causality="output" variability="continuous" description="lateral acceleration of wheelset[3].y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="body.ay" valueReference="82" causality="output" variability="continuous" description="lateral acceleration of body.y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="wheelset[1].left.Fx" valueReference="83" causality="output" variability="continuous" description="longitudinal creep force on the left wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="wheelset[1].left.Fy" valueReference="84" causality="output" variability="continuous" description="lateral creep force on the left wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="wheelset[1].right.Fx" valueReference="85" causality="output" variability="continuous" description="longitudinal creep force on the right wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="wheelset[1].right.Fy" valueReference="86" causality="output" variability="continuous" description="lateral creep force on the right wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="wheelset[2].left.Fx" valueReference="87" causality="output" variability="continuous" description="longitudinal creep force on the left wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="wheelset[2].left.Fy" valueReference="88" causality="output" variability="continuous" description="lateral creep force on the left wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="wheelset[2].right.Fx" valueReference="89" causality="output" variability="continuous" description="longitudinal creep force on the right wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="wheelset[2].right.Fy" valueReference="90" causality="output" variability="continuous" description="lateral creep force on the right wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="wheelset[3].left.Fx" valueReference="91" causality="output" variability="continuous" description="longitudinal creep force on the left wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="wheelset[3].left.Fy" valueReference="92" causality="output" variability="continuous" description="lateral creep force on the left wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="wheelset[3].right.Fx" valueReference="93" causality="output" variability="continuous" description="longitudinal creep force on the right wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="wheelset[3].right.Fy" valueReference="94" causality="output" variability="continuous" description="lateral creep force on the right wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="stability.margin" valueReference="95" causality="output" variability="continuous" description="real part of the least-damped eigenvalue of the linear vehicle at the current speed (&gt; 0: unstable)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="stability.frequency" valueReference="96" causality="output" variability="continuous" description="frequency of the least-damped eigenvalue at the current speed">
      <Real unit="Hz"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="84" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="85" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="86" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="87" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="88" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="89" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="90" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="91" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="92" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="93" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="94" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="95" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="96" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="97" dependencies="1" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="29" dependencies="30" dependenciesKind="dependent"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
