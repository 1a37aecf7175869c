<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wickens-steered-bogie" guid="{662ec7ad-1f12-5bab-91c6-01adc172e8e3}" description="Bogie vehicle with wheelsets steered from an inter-wheelset member by linkages ka, kb and shear stiffness kc (Fig 6.14)" author="railfmu" version="0.1.0" license="Apache-2.0" generationTool="railfmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="wheelset[4].steer_torque" valueReference="7" causality="input" variability="continuous" description="yaw torque applied to the wheelset (active steering), positive turning the front towards +y">
      <Real unit="N.m" displayUnit="kN.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="I" valueReference="8" causality="parameter" variability="fixed" description="wheelset yaw inertia I (Table 7.1)">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="700.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="Ixb" valueReference="9" causality="parameter" variability="fixed" description="car body roll inertia Ixb (chosen)">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="50000.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="Ixf" valueReference="10" causality="parameter" variability="fixed" description="bogie frame roll inertia Ixf (chosen)">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="1600.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="Iy" valueReference="11" causality="parameter" variability="fixed" description="wheelset spin inertia Iy (Table 7.1)">
      <Real unit="kg.m2" min="0.0" max="10000000000.0" start="250.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="Izb" valueReference="12" causality="parameter" variability="fixed" description="car body yaw inertia Izb (chosen: a 24 m body)">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="1800000.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="Izf" valueReference="13" causality="parameter" variability="fixed" description="bogie frame yaw inertia Izf (chosen)">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="2500.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="W" valueReference="14" causality="calculatedParameter" variability="fixed" initial="calculated" description="axle load W = (mb + 2 mf + 4 m) g / 4 (100.55 kN, the load of Table 7.1&apos;s creep coefficients); calculated: (mb + 2*mf + 4*m)*9.81/4 (follows the parameters it names; cannot be set)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="c" valueReference="15" causality="parameter" variability="fixed" description="semi-distance between the bogie centres c (chosen)">
      <Real unit="m" min="-1000.0" max="1000.0" start="9.5"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="ca" valueReference="16" causality="parameter" variability="fixed" description="steering damping of the outer wheelset">
      <Real unit="N.m.s/rad" min="0.0" max="100000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="cb" valueReference="17" causality="parameter" variability="fixed" description="steering damping of the inner wheelset">
      <Real unit="N.m.s/rad" min="0.0" max="100000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="cc" valueReference="18" causality="parameter" variability="fixed" description="inter-wheelset shear damping">
      <Real unit="N.s/m" min="0.0" max="100000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="cphi1" valueReference="19" causality="parameter" variability="fixed" description="primary roll damping per wheelset cφ1 (chosen)">
      <Real unit="N.m.s/rad" min="0.0" max="100000000000.0" start="10000.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="cphi2" valueReference="20" causality="parameter" variability="fixed" description="secondary roll damping per bogie cφ2 (chosen)">
      <Real unit="N.m.s/rad" min="0.0" max="100000000000.0" start="40000.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="cpsi2" valueReference="21" causality="parameter" variability="fixed" description="secondary yaw damping per bogie cψ2 (chosen)">
      <Real unit="N.m.s/rad" min="0.0" max="100000000000.0" start="400000.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="cy1" valueReference="22" causality="parameter" variability="fixed" description="lateral damping wheelset-frame cy1">
      <Real unit="N.s/m" min="0.0" max="100000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="cy2" valueReference="23" causality="parameter" variability="fixed" description="secondary lateral damping per bogie cy2 (chosen)">
      <Real unit="N.s/m" min="0.0" max="100000000000.0" start="30000.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="delta0" valueReference="24" causality="parameter" variability="fixed" description="contact angle at central position δ0 (Fig 2.2 profile)">
      <Real unit="rad" min="-1.5" max="1.5" start="0.0493"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="epsilon" valueReference="25" causality="parameter" variability="fixed" description="contact angle parameter ε (Fig 2.2 profile)">
      <Real unit="1" min="-1000.0" max="1000.0" start="6.423"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="f11" valueReference="26" causality="parameter" variability="fixed" description="longitudinal creep coefficient f11 (Table 7.1)">
      <Real unit="N" min="0.0" max="100000000000.0" start="8830000.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="f22" valueReference="27" causality="parameter" variability="fixed" description="lateral creep coefficient f22 (Table 7.1)">
      <Real unit="N" min="0.0" max="100000000000.0" start="8060000.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="f23" valueReference="28" causality="parameter" variability="fixed" description="lateral/spin creep coefficient f23 (Table 7.1)">
      <Real unit="N.m" min="-100000000000.0" max="100000000000.0" start="17700.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="f33" valueReference="29" causality="parameter" variability="fixed" description="spin creep coefficient f33 (not printed in the book; chosen; unused by the linear model)">
      <Real unit="N.m2" min="0.0" max="100000000000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="h" valueReference="30" causality="parameter" variability="fixed" description="bogie semi-wheelbase h (chosen)">
      <Real unit="m" start="1.25"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="hb" valueReference="31" causality="parameter" variability="fixed" description="height of the car body&apos;s centre of mass above the rail (chosen)">
      <Real unit="m" start="1.8"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="hf" valueReference="32" causality="parameter" variability="fixed" description="height of the bogie frame&apos;s centre of mass above the rail (chosen)">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="hp" valueReference="33" causality="calculatedParameter" variability="fixed" initial="calculated" description="height of the primary lateral suspension above the rail: the axle centre; calculated: r0 (follows the parameters it names; cannot be set)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="hs" valueReference="34" causality="parameter" variability="fixed" description="height of the secondary suspension above the rail (chosen)">
      <Real unit="m" start="0.85"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="ka" valueReference="35" causality="parameter" variability="fixed" description="steering stiffness of the outer wheelset ka (chosen)">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="5000000.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="kb" valueReference="36" causality="calculatedParameter" variability="fixed" initial="calculated" description="steering stiffness of the inner wheelset kb = (ρ/σ) ka (§6.9: no static instability); calculated: ka*rho/sigma (follows the parameters it names; cannot be set)">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="kc" valueReference="37" causality="parameter" variability="fixed" description="inter-wheelset shear stiffness kc (chosen)">
      <Real unit="N/m" min="0.0" max="1000000000000000.0" start="2000000.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="kphi1" valueReference="38" causality="parameter" variability="fixed" description="primary roll stiffness per wheelset kφ1 (chosen)">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="1200000.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="kphi2" valueReference="39" causality="parameter" variability="fixed" description="secondary roll stiffness per bogie kφ2 (chosen)">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="800000.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="kpsi2" valueReference="40" causality="parameter" variability="fixed" description="secondary yaw stiffness per bogie kψ2 (zero: the bogies must turn freely against the body to steer perfectly)">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="ky1" valueReference="41" causality="parameter" variability="fixed" description="lateral stiffness wheelset-frame ky1 (Fig 6.21 caption: 6 MN/m)">
      <Real unit="N/m" min="0.0" max="1000000000000000.0" start="6000000.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="ky2" valueReference="42" causality="parameter" variability="fixed" description="secondary lateral stiffness per bogie ky2 (chosen)">
      <Real unit="N/m" min="0.0" max="1000000000000000.0" start="300000.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="l" valueReference="43" causality="parameter" variability="fixed" description="half the distance between contact points l">
      <Real unit="m" min="0.001" max="10.0" start="0.7452"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="lambda" valueReference="44" causality="parameter" variability="fixed" description="conicity λ (the value fitted to Table 7.2)">
      <Real unit="1" min="-1000.0" max="1000.0" start="0.1143"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="m" valueReference="45" causality="parameter" variability="fixed" description="wheelset mass m (Table 7.1)">
      <Real unit="kg" min="0.001" max="10000000.0" start="1250.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="mb" valueReference="46" causality="parameter" variability="fixed" description="car body mass mb (chosen)">
      <Real unit="kg" min="0.001" max="10000000.0" start="31000.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="mf" valueReference="47" causality="parameter" variability="fixed" description="bogie frame mass mf (chosen)">
      <Real unit="kg" min="0.001" max="10000000.0" start="2500.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="r0" valueReference="48" causality="parameter" variability="fixed" description="nominal rolling radius r0">
      <Real unit="m" min="0.001" max="10.0" start="0.45"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="rho" valueReference="49" causality="calculatedParameter" variability="fixed" initial="calculated" description="ρ = 1 + h/c; calculated: 1 + h/c (follows the parameters it names; cannot be set)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="sigma" valueReference="50" causality="calculatedParameter" variability="fixed" initial="calculated" description="σ = 1 − h/c; calculated: 1 - h/c (follows the parameters it names; cannot be set)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="wheelset[1].y_start" valueReference="51" causality="parameter" variability="fixed" description="initial value of wheelset[1].y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="wheelset[1].psi_start" valueReference="52" causality="parameter" variability="fixed" description="initial value of wheelset[1].psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="wheelset[2].y_start" valueReference="53" causality="parameter" variability="fixed" description="initial value of wheelset[2].y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="wheelset[2].psi_start" valueReference="54" causality="parameter" variability="fixed" description="initial value of wheelset[2].psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="wheelset[3].y_start" valueReference="55" causality="parameter" variability="fixed" description="initial value of wheelset[3].y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="wheelset[3].psi_start" valueReference="56" causality="parameter" variability="fixed" description="initial value of wheelset[3].psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="wheelset[4].y_start" valueReference="57" causality="parameter" variability="fixed" description="initial value of wheelset[4].y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="wheelset[4].psi_start" valueReference="58" causality="parameter" variability="fixed" description="initial value of wheelset[4].psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="body.y_start" valueReference="59" causality="parameter" variability="fixed" description="initial value of body.y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="body.phi_start" valueReference="60" causality="parameter" variability="fixed" description="initial value of body.phi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="body.psi_start" valueReference="61" causality="parameter" variability="fixed" description="initial value of body.psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="f1.y_start" valueReference="62" causality="parameter" variability="fixed" description="initial value of f1.y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="f1.phi_start" valueReference="63" causality="parameter" variability="fixed" description="initial value of f1.phi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="f1.psi_start" valueReference="64" causality="parameter" variability="fixed" description="initial value of f1.psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="f2.y_start" valueReference="65" causality="parameter" variability="fixed" description="initial value of f2.y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="f2.phi_start" valueReference="66" causality="parameter" variability="fixed" description="initial value of f2.phi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="f2.psi_start" valueReference="67" causality="parameter" variability="fixed" description="initial value of f2.psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="wheelset[1].y_rate_start" valueReference="68" causality="parameter" variability="fixed" description="initial rate of change of wheelset[1].y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="wheelset[1].psi_rate_start" valueReference="69" causality="parameter" variability="fixed" description="initial rate of change of wheelset[1].psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="wheelset[2].y_rate_start" valueReference="70" causality="parameter" variability="fixed" description="initial rate of change of wheelset[2].y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="wheelset[2].psi_rate_start" valueReference="71" causality="parameter" variability="fixed" description="initial rate of change of wheelset[2].psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="wheelset[3].y_rate_start" valueReference="72" causality="parameter" variability="fixed" description="initial rate of change of wheelset[3].y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="wheelset[3].psi_rate_start" valueReference="73" causality="parameter" variability="fixed" description="initial rate of change of wheelset[3].psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="wheelset[4].y_rate_start" valueReference="74" causality="parameter" variability="fixed" description="initial rate of change of wheelset[4].y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="wheelset[4].psi_rate_start" valueReference="75" causality="parameter" variability="fixed" description="initial rate of change of wheelset[4].psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="body.y_rate_start" valueReference="76" causality="parameter" variability="fixed" description="initial rate of change of body.y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="body.phi_rate_start" valueReference="77" causality="parameter" variability="fixed" description="initial rate of change of body.phi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="body.psi_rate_start" valueReference="78" causality="parameter" variability="fixed" description="initial rate of change of body.psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="f1.y_rate_start" valueReference="79" causality="parameter" variability="fixed" description="initial rate of change of f1.y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="f1.phi_rate_start" valueReference="80" causality="parameter" variability="fixed" description="initial rate of change of f1.phi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="f1.psi_rate_start" valueReference="81" causality="parameter" variability="fixed" description="initial rate of change of f1.psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="f2.y_rate_start" valueReference="82" causality="parameter" variability="fixed" description="initial rate of change of f2.y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="f2.phi_rate_start" valueReference="83" causality="parameter" variability="fixed" description="initial rate of change of f2.phi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="f2.psi_rate_start" valueReference="84" causality="parameter" variability="fixed" description="initial rate of change of f2.psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="wheelset[1].y" valueReference="85" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="wheelset[1].psi" valueReference="86" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="wheelset[2].y" valueReference="87" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="wheelset[2].psi" valueReference="88" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="wheelset[3].y" valueReference="89" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="wheelset[3].psi" valueReference="90" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="wheelset[4].y" valueReference="91" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="wheelset[4].psi" valueReference="92" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="body.y" valueReference="93" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="body.phi" valueReference="94" causality="output" variability="continuous" description="roll angle">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="body.psi" valueReference="95" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="f1.y" valueReference="96" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="f1.phi" valueReference="97" causality="output" variability="continuous" description="roll angle">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="f1.psi" valueReference="98" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="f2.y" valueReference="99" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="f2.phi" valueReference="100" causality="output" variability="continuous" description="roll angle">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="f2.psi" valueReference="101" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="wheelset[1].y_rate" valueReference="102" causality="output" variability="continuous" description="rate of change of wheelset[1].y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="wheelset[1].psi_rate" valueReference="103" causality="output" variability="continuous" description="rate of change of wheelset[1].psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="wheelset[2].y_rate" valueReference="104" causality="output" variability="continuous" description="rate of change of wheelset[2].y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="wheelset[2].psi_rate" valueReference="105" causality="output" variability="continuous" description="rate of change of wheelset[2].psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="wheelset[3].y_rate" valueReference="106" causality="output" variability="continuous" description="rate of change of wheelset[3].y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="wheelset[3].psi_rate" valueReference="107" causality="output" variability="continuous" description="rate of change of wheelset[3].psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="wheelset[4].y_rate" valueReference="108" causality="output" variability="continuous" description="rate of change of wheelset[4].y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="wheelset[4].psi_rate" valueReference="109" causality="output" variability="continuous" description="rate of change of wheelset[4].psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="body.y_rate" valueReference="110" causality="output" variability="continuous" description="rate of change of body.y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="body.phi_rate" valueReference="111" causality="output" variability="continuous" description="rate of change of body.phi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="body.psi_rate" valueReference="112" causality="output" variability="continuous" description="rate of change of body.psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="f1.y_rate" valueReference="113" causality="output" variability="continuous" description="rate of change of f1.y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="f1.phi_rate" valueReference="114" causality="output" variability="continuous" description="rate of change of f1.phi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="f1.psi_rate" valueReference="115" causality="output" variability="continuous" description="rate of change of f1.psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="f2.y_rate" valueReference="116" causality="output" variability="continuous" description="rate of change of f2.y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="f2.phi_rate" valueReference="117" causality="output" variability="continuous" description="rate of change of f2.phi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="f2.psi_rate" valueReference="118" causality="output" variability="continuous" description="rate of change of f2.psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="wheelset[1].ay" valueReference="119" causality="output" variability="continuous" description="lateral acceleration of wheelset[1].y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="wheelset[2].ay" valueReference="120" causality="output" variability="continuous" description="lateral acceleration of wheelset[2].y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="wheelset[3].ay" valueReference="121" causality="output" variability="continuous" description="lateral acceleration of wheelset[3].y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="wheelset[4].ay" valueReference="122" causality="output" variability="continuous" description="lateral acceleration of wheelset[4].y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="body.ay" valueReference="123" causality="output" variability="continuous" description="lateral acceleration of body.y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="f1.ay" valueReference="124" causality="output" variability="continuous" description="lateral acceleration of f1.y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="f2.ay" valueReference="125" causality="output" variability="continuous" description="lateral acceleration of f2.y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="wheelset[1].left.Fx" valueReference="126" causality="output" variability="continuous" description="longitudinal creep force on the left wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="wheelset[1].left.Fy" valueReference="127" causality="output" variability="continuous" description="lateral creep force on the left wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="wheelset[1].right.Fx" valueReference="128" causality="output" variability="continuous" description="longitudinal creep force on the right wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="wheelset[1].right.Fy" valueReference="129" causality="output" variability="continuous" description="lateral creep force on the right wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="wheelset[2].left.Fx" valueReference="130" causality="output" variability="continuous" description="longitudinal creep force on the left wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="wheelset[2].left.Fy" valueReference="131" causality="output" variability="continuous" description="lateral creep force on the left wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="wheelset[2].right.Fx" valueReference="132" causality="output" variability="continuous" description="longitudinal creep force on the right wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="wheelset[2].right.Fy" valueReference="133" causality="output" variability="continuous" description="lateral creep force on the right wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="wheelset[3].left.Fx" valueReference="134" causality="output" variability="continuous" description="longitudinal creep force on the left wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="wheelset[3].left.Fy" valueReference="135" causality="output" variability="continuous" description="lateral creep force on the left wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="wheelset[3].right.Fx" valueReference="136" causality="output" variability="continuous" description="longitudinal creep force on the right wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="wheelset[3].right.Fy" valueReference="137" causality="output" variability="continuous" description="lateral creep force on the right wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="wheelset[4].left.Fx" valueReference="138" causality="output" variability="continuous" description="longitudinal creep force on the left wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="wheelset[4].left.Fy" valueReference="139" causality="output" variability="continuous" description="lateral creep force on the left wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="wheelset[4].right.Fx" valueReference="140" causality="output" variability="continuous" description="longitudinal creep force on the right wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="wheelset[4].right.Fy" valueReference="141" causality="output" variability="continuous" description="lateral creep force on the right wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="stability.margin" valueReference="142" causality="output" variability="continuous" description="real part of the least-damped eigenvalue of the linear vehicle at the current speed (&gt; 0: unstable)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="stability.frequency" valueReference="143" causality="output" variability="continuous" description="frequency of the least-damped eigenvalue at the current speed">
      <Real unit="Hz"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="125" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="126" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="127" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="128" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="129" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="130" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="131" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="132" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="133" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="134" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="135" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="136" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="137" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="138" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="139" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="140" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="141" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="142" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="143" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="144" dependencies="1" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="15" dependencies="46 47 48" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="34" dependencies="49" dependenciesKind="dependent"/>
      <Unknown index="37" dependencies="16 31 36" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="50" dependencies="16 31" dependenciesKind="dependent dependent"/>
      <Unknown index="51" dependencies="16 31" dependenciesKind="dependent dependent"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
