<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="manchester-coach" guid="{eb19b647-71ad-ef6c-14b7-c30846d9bdc3}" description="Manchester benchmark vehicle 1: passenger coach, car body on two bogie frames, four wheelsets, S1002 wheels on UIC60 1:40 rails" author="railfmu" version="0.1.0" license="Apache-2.0" generationTool="railfmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="I" valueReference="8" causality="parameter" variability="fixed" description="wheelset yaw inertia Jz">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="1120.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="Ixb" valueReference="9" causality="parameter" variability="fixed" description="car body roll inertia Jx">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="56800.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="Ixf" valueReference="10" causality="parameter" variability="fixed" description="bogie frame roll inertia Jx">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="1722.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="Iy" valueReference="11" causality="parameter" variability="fixed" description="wheelset spin inertia Jy">
      <Real unit="kg.m2" min="0.0" max="10000000000.0" start="112.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="Izb" valueReference="12" causality="parameter" variability="fixed" description="car body yaw inertia Jz">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="1970000.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="Izf" valueReference="13" causality="parameter" variability="fixed" description="bogie frame yaw inertia Jz">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="3067.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="W" valueReference="14" causality="calculatedParameter" variability="fixed" initial="calculated" description="axle load W = (mb + 2 mf + 4 m) g / 4; calculated: (mb + 2*mf + 4*m)*9.81/4 (follows the parameters it names; cannot be set)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="bp" valueReference="15" causality="parameter" variability="fixed" description="lateral semi-spacing of the primary springs">
      <Real unit="m" start="1.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="bs" valueReference="16" causality="parameter" variability="fixed" description="lateral semi-spacing of the secondary springs">
      <Real unit="m" start="1.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="c" valueReference="17" causality="parameter" variability="fixed" description="semi-distance between the bogie centres">
      <Real unit="m" min="-1000.0" max="1000.0" start="9.5"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="cphi1" valueReference="18" causality="calculatedParameter" variability="fixed" initial="calculated" description="primary roll damping per wheelset cφ1 = 2 cz b²; calculated: 2*cz_p*bp^2 (follows the parameters it names; cannot be set)">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="cphi2" valueReference="19" causality="calculatedParameter" variability="fixed" initial="calculated" description="secondary roll damping per bogie cφ2 = 2 cz b²; calculated: 2*cz_s*bs^2 (follows the parameters it names; cannot be set)">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="cpsi1" valueReference="20" causality="calculatedParameter" variability="fixed" initial="calculated" description="primary yaw damping per wheelset cψ1 = 2 cx b²; calculated: 2*cx_p*bp^2 (follows the parameters it names; cannot be set)">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="cpsi2" valueReference="21" causality="parameter" variability="fixed" description="secondary yaw damping per bogie (none listed)">
      <Real unit="N.m.s/rad" min="0.0" max="100000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="cx_p" valueReference="22" causality="parameter" variability="fixed" description="primary longitudinal damping per axlebox cx (one source only)">
      <Real unit="N.s/m" start="15000.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="cy1" valueReference="23" causality="calculatedParameter" variability="fixed" initial="calculated" description="primary lateral damping per wheelset cy1 = 2 cy; calculated: 2*cy_p (follows the parameters it names; cannot be set)">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="cy2" valueReference="24" causality="calculatedParameter" variability="fixed" initial="calculated" description="secondary lateral damping per bogie cy2 = 2 cy; calculated: 2*cy_s (follows the parameters it names; cannot be set)">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="cy_p" valueReference="25" causality="parameter" variability="fixed" description="primary lateral damping per axlebox cy (one source only)">
      <Real unit="N.s/m" start="2000.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="cy_s" valueReference="26" causality="parameter" variability="fixed" description="secondary lateral damping per side cy">
      <Real unit="N.s/m" start="32000.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="cz_p" valueReference="27" causality="parameter" variability="fixed" description="primary vertical damping per axlebox cz">
      <Real unit="N.s/m" start="4000.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="cz_s" valueReference="28" causality="parameter" variability="fixed" description="secondary vertical damping per side cz">
      <Real unit="N.s/m" start="20000.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="delta0" valueReference="29" causality="parameter" variability="fixed" description="central contact angle δ0 (contact module)">
      <Real unit="rad" min="-1.5" max="1.5" start="0.024299"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="epsilon" valueReference="30" causality="parameter" variability="fixed" description="contact angle parameter ε, secant over ±3 mm (contact module)">
      <Real unit="1" min="-1000.0" max="1000.0" start="10.2492"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="f11" valueReference="31" causality="parameter" variability="fixed" description="longitudinal creep coefficient per wheel f11 (Kalker, Hertz under W/2)">
      <Real unit="N" min="0.0" max="100000000000.0" start="12711900.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="f22" valueReference="32" causality="parameter" variability="fixed" description="lateral creep coefficient per wheel f22 (Kalker, Hertz under W/2)">
      <Real unit="N" min="0.0" max="100000000000.0" start="10293100.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="f23" valueReference="33" causality="parameter" variability="fixed" description="lateral/spin creep coefficient per wheel f23 (Kalker, Hertz under W/2)">
      <Real unit="N.m" min="-100000000000.0" max="100000000000.0" start="20637.2"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="f33" valueReference="34" causality="parameter" variability="fixed" description="spin creep coefficient per wheel f33 (Kalker, Hertz under W/2)">
      <Real unit="N.m2" min="0.0" max="100000000000.0" start="279.658"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="h" valueReference="35" causality="parameter" variability="fixed" description="bogie semi-wheelbase">
      <Real unit="m" start="1.28"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="hb" valueReference="36" causality="parameter" variability="fixed" description="height of the car body&apos;s centre of mass above the rail">
      <Real unit="m" start="1.8"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="hf" valueReference="37" causality="parameter" variability="fixed" description="height of the bogie frame&apos;s centre of mass above the rail">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="hp" valueReference="38" causality="calculatedParameter" variability="fixed" initial="calculated" description="height of the primary lateral suspension above the rail (not given; the axle centre); calculated: r0 (follows the parameters it names; cannot be set)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="hs" valueReference="39" causality="parameter" variability="fixed" description="height of the secondary suspension above the rail">
      <Real unit="m" start="0.8275"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="karb" valueReference="40" causality="parameter" variability="fixed" description="anti-roll bar roll stiffness per bogie">
      <Real unit="N.m/rad" start="940000.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="karb_psi" valueReference="41" causality="parameter" variability="fixed" description="anti-roll bar bending (yaw) stiffness per bogie">
      <Real unit="N.m/rad" start="10500.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="kphi1" valueReference="42" causality="calculatedParameter" variability="fixed" initial="calculated" description="primary roll stiffness per wheelset kφ1 = 2 kz b²; calculated: 2*kz_p*bp^2 (follows the parameters it names; cannot be set)">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="kphi2" valueReference="43" causality="calculatedParameter" variability="fixed" initial="calculated" description="secondary roll stiffness per bogie kφ2 = 2 kz b² + anti-roll bar; calculated: 2*kz_s*bs^2 + karb (follows the parameters it names; cannot be set)">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="kpsi1" valueReference="44" causality="calculatedParameter" variability="fixed" initial="calculated" description="primary yaw stiffness per wheelset kψ1 = 2 kx b²; calculated: 2*kx_p*bp^2 (follows the parameters it names; cannot be set)">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="kpsi2" valueReference="45" causality="calculatedParameter" variability="fixed" initial="calculated" description="secondary yaw stiffness per bogie kψ2 = 2 kx b² + anti-roll bar bending; calculated: 2*kx_s*bs^2 + karb_psi (follows the parameters it names; cannot be set)">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="kx_p" valueReference="46" causality="parameter" variability="fixed" description="primary longitudinal stiffness per axlebox kx">
      <Real unit="N/m" start="31391000.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="kx_s" valueReference="47" causality="parameter" variability="fixed" description="secondary longitudinal stiffness per side kx">
      <Real unit="N/m" start="160000.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="ky1" valueReference="48" causality="calculatedParameter" variability="fixed" initial="calculated" description="primary lateral stiffness per wheelset ky1 = 2 ky; calculated: 2*ky_p (follows the parameters it names; cannot be set)">
      <Real unit="N/m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="ky2" valueReference="49" causality="calculatedParameter" variability="fixed" initial="calculated" description="secondary lateral stiffness per bogie ky2 = 2 ky; calculated: 2*ky_s (follows the parameters it names; cannot be set)">
      <Real unit="N/m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="ky_p" valueReference="50" causality="parameter" variability="fixed" description="primary lateral stiffness per axlebox ky">
      <Real unit="N/m" start="3884000.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="ky_s" valueReference="51" causality="parameter" variability="fixed" description="secondary lateral stiffness per side ky">
      <Real unit="N/m" start="160000.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="kz_p" valueReference="52" causality="parameter" variability="fixed" description="primary vertical stiffness per axlebox kz (one source: 1200 kN/m)">
      <Real unit="N/m" start="1220000.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="kz_s" valueReference="53" causality="parameter" variability="fixed" description="secondary vertical stiffness per side kz">
      <Real unit="N/m" start="430000.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="l" valueReference="54" causality="parameter" variability="fixed" description="half the distance between the central contact points l (contact module)">
      <Real unit="m" min="0.001" max="10.0" start="0.753248"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="lambda" valueReference="55" causality="parameter" variability="fixed" description="equivalent conicity λe at 3 mm amplitude (EN 15302; contact module)">
      <Real unit="1" min="-1000.0" max="1000.0" start="0.185148"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="m" valueReference="56" causality="parameter" variability="fixed" description="wheelset mass">
      <Real unit="kg" min="0.001" max="10000000.0" start="1813.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="mb" valueReference="57" causality="parameter" variability="fixed" description="car body mass">
      <Real unit="kg" min="0.001" max="10000000.0" start="32000.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="mf" valueReference="58" causality="parameter" variability="fixed" description="bogie frame mass">
      <Real unit="kg" min="0.001" max="10000000.0" start="2615.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="r0" valueReference="59" causality="parameter" variability="fixed" description="rolling radius at the central position r0 (S1002/UIC60 1:40, contact module)">
      <Real unit="m" min="0.001" max="10.0" start="0.459906"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="wheelset[1].y_start" valueReference="60" causality="parameter" variability="fixed" description="initial value of wheelset[1].y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="wheelset[1].psi_start" valueReference="61" causality="parameter" variability="fixed" description="initial value of wheelset[1].psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="wheelset[2].y_start" valueReference="62" causality="parameter" variability="fixed" description="initial value of wheelset[2].y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="wheelset[2].psi_start" valueReference="63" causality="parameter" variability="fixed" description="initial value of wheelset[2].psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="wheelset[3].y_start" valueReference="64" causality="parameter" variability="fixed" description="initial value of wheelset[3].y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="wheelset[3].psi_start" valueReference="65" causality="parameter" variability="fixed" description="initial value of wheelset[3].psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="wheelset[4].y_start" valueReference="66" causality="parameter" variability="fixed" description="initial value of wheelset[4].y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="wheelset[4].psi_start" valueReference="67" causality="parameter" variability="fixed" description="initial value of wheelset[4].psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="body.y_start" valueReference="68" causality="parameter" variability="fixed" description="initial value of body.y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="body.phi_start" valueReference="69" causality="parameter" variability="fixed" description="initial value of body.phi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="body.psi_start" valueReference="70" causality="parameter" variability="fixed" description="initial value of body.psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="f1.y_start" valueReference="71" causality="parameter" variability="fixed" description="initial value of f1.y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="f1.phi_start" valueReference="72" causality="parameter" variability="fixed" description="initial value of f1.phi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="f1.psi_start" valueReference="73" causality="parameter" variability="fixed" description="initial value of f1.psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="f2.y_start" valueReference="74" causality="parameter" variability="fixed" description="initial value of f2.y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="f2.phi_start" valueReference="75" causality="parameter" variability="fixed" description="initial value of f2.phi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="f2.psi_start" valueReference="76" causality="parameter" variability="fixed" description="initial value of f2.psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="wheelset[1].y_rate_start" valueReference="77" causality="parameter" variability="fixed" description="initial rate of change of wheelset[1].y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="wheelset[1].psi_rate_start" valueReference="78" causality="parameter" variability="fixed" description="initial rate of change of wheelset[1].psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="wheelset[2].y_rate_start" valueReference="79" causality="parameter" variability="fixed" description="initial rate of change of wheelset[2].y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="wheelset[2].psi_rate_start" valueReference="80" causality="parameter" variability="fixed" description="initial rate of change of wheelset[2].psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="wheelset[3].y_rate_start" valueReference="81" causality="parameter" variability="fixed" description="initial rate of change of wheelset[3].y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="wheelset[3].psi_rate_start" valueReference="82" causality="parameter" variability="fixed" description="initial rate of change of wheelset[3].psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="wheelset[4].y_rate_start" valueReference="83" causality="parameter" variability="fixed" description="initial rate of change of wheelset[4].y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="wheelset[4].psi_rate_start" valueReference="84" causality="parameter" variability="fixed" description="initial rate of change of wheelset[4].psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="body.y_rate_start" valueReference="85" causality="parameter" variability="fixed" description="initial rate of change of body.y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="body.phi_rate_start" valueReference="86" causality="parameter" variability="fixed" description="initial rate of change of body.phi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="body.psi_rate_start" valueReference="87" causality="parameter" variability="fixed" description="initial rate of change of body.psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="f1.y_rate_start" valueReference="88" causality="parameter" variability="fixed" description="initial rate of change of f1.y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="f1.phi_rate_start" valueReference="89" causality="parameter" variability="fixed" description="initial rate of change of f1.phi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="f1.psi_rate_start" valueReference="90" causality="parameter" variability="fixed" description="initial rate of change of f1.psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="f2.y_rate_start" valueReference="91" causality="parameter" variability="fixed" description="initial rate of change of f2.y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="f2.phi_rate_start" valueReference="92" causality="parameter" variability="fixed" description="initial rate of change of f2.phi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="f2.psi_rate_start" valueReference="93" causality="parameter" variability="fixed" description="initial rate of change of f2.psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="wheelset[1].y" valueReference="94" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="wheelset[1].psi" valueReference="95" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="wheelset[2].y" valueReference="96" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="wheelset[2].psi" valueReference="97" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="wheelset[3].y" valueReference="98" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="wheelset[3].psi" valueReference="99" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="wheelset[4].y" valueReference="100" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="wheelset[4].psi" valueReference="101" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="body.y" valueReference="102" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="body.phi" valueReference="103" causality="output" variability="continuous" description="roll angle">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="body.psi" valueReference="104" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="f1.y" valueReference="105" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="f1.phi" valueReference="106" causality="output" variability="continuous" description="roll angle">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="f1.psi" valueReference="107" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="f2.y" valueReference="108" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="f2.phi" valueReference="109" causality="output" variability="continuous" description="roll angle">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="f2.psi" valueReference="110" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="wheelset[1].y_rate" valueReference="111" causality="output" variability="continuous" description="rate of change of wheelset[1].y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="wheelset[1].psi_rate" valueReference="112" causality="output" variability="continuous" description="rate of change of wheelset[1].psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="wheelset[2].y_rate" valueReference="113" causality="output" variability="continuous" description="rate of change of wheelset[2].y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="wheelset[2].psi_rate" valueReference="114" causality="output" variability="continuous" description="rate of change of wheelset[2].psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="wheelset[3].y_rate" valueReference="115" causality="output" variability="continuous" description="rate of change of wheelset[3].y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="wheelset[3].psi_rate" valueReference="116" causality="output" variability="continuous" description="rate of change of wheelset[3].psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="wheelset[4].y_rate" valueReference="117" causality="output" variability="continuous" description="rate of change of wheelset[4].y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="wheelset[4].psi_rate" valueReference="118" causality="output" variability="continuous" description="rate of change of wheelset[4].psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="body.y_rate" valueReference="119" causality="output" variability="continuous" description="rate of change of body.y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="body.phi_rate" valueReference="120" causality="output" variability="continuous" description="rate of change of body.phi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="body.psi_rate" valueReference="121" causality="output" variability="continuous" description="rate of change of body.psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="f1.y_rate" valueReference="122" causality="output" variability="continuous" description="rate of change of f1.y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="f1.phi_rate" valueReference="123" causality="output" variability="continuous" description="rate of change of f1.phi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="f1.psi_rate" valueReference="124" causality="output" variability="continuous" description="rate of change of f1.psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="f2.y_rate" valueReference="125" causality="output" variability="continuous" description="rate of change of f2.y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="f2.phi_rate" valueReference="126" causality="output" variability="continuous" description="rate of change of f2.phi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="f2.psi_rate" valueReference="127" causality="output" variability="continuous" description="rate of change of f2.psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="wheelset[1].ay" valueReference="128" causality="output" variability="continuous" description="lateral acceleration of wheelset[1].y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="wheelset[2].ay" valueReference="129" causality="output" variability="continuous" description="lateral acceleration of wheelset[2].y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="wheelset[3].ay" valueReference="130" causality="output" variability="continuous" description="lateral acceleration of wheelset[3].y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="wheelset[4].ay" valueReference="131" causality="output" variability="continuous" description="lateral acceleration of wheelset[4].y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="body.ay" valueReference="132" causality="output" variability="continuous" description="lateral acceleration of body.y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="f1.ay" valueReference="133" causality="output" variability="continuous" description="lateral acceleration of f1.y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="f2.ay" valueReference="134" causality="output" variability="continuous" description="lateral acceleration of f2.y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="wheelset[1].left.Fx" valueReference="135" causality="output" variability="continuous" description="longitudinal creep force on the left wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="wheelset[1].left.Fy" valueReference="136" causality="output" variability="continuous" description="lateral creep force on the left wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="wheelset[1].right.Fx" valueReference="137" causality="output" variability="continuous" description="longitudinal creep force on the right wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="wheelset[1].right.Fy" valueReference="138" causality="output" variability="continuous" description="lateral creep force on the right wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="wheelset[2].left.Fx" valueReference="139" causality="output" variability="continuous" description="longitudinal creep force on the left wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="wheelset[2].left.Fy" valueReference="140" causality="output" variability="continuous" description="lateral creep force on the left wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="wheelset[2].right.Fx" valueReference="141" causality="output" variability="continuous" description="longitudinal creep force on the right wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="wheelset[2].right.Fy" valueReference="142" causality="output" variability="continuous" description="lateral creep force on the right wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="wheelset[3].left.Fx" valueReference="143" causality="output" variability="continuous" description="longitudinal creep force on the left wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="wheelset[3].left.Fy" valueReference="144" causality="output" variability="continuous" description="lateral creep force on the left wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="wheelset[3].right.Fx" valueReference="145" causality="output" variability="continuous" description="longitudinal creep force on the right wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="wheelset[3].right.Fy" valueReference="146" causality="output" variability="continuous" description="lateral creep force on the right wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="wheelset[4].left.Fx" valueReference="147" causality="output" variability="continuous" description="longitudinal creep force on the left wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="wheelset[4].left.Fy" valueReference="148" causality="output" variability="continuous" description="lateral creep force on the left wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="wheelset[4].right.Fx" valueReference="149" causality="output" variability="continuous" description="longitudinal creep force on the right wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="wheelset[4].right.Fy" valueReference="150" causality="output" variability="continuous" description="lateral creep force on the right wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="stability.margin" valueReference="151" causality="output" variability="continuous" description="real part of the least-damped eigenvalue of the linear vehicle at the current speed (&gt; 0: unstable)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="stability.frequency" valueReference="152" causality="output" variability="continuous" description="frequency of the least-damped eigenvalue at the current speed">
      <Real unit="Hz"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="134" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="135" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="136" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="137" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="138" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="139" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="140" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="141" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="142" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="143" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="144" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="145" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="146" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="147" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="148" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="149" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="150" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="151" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="152" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="153" dependencies="1" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="15" dependencies="57 58 59" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="19" dependencies="16 28" dependenciesKind="dependent dependent"/>
      <Unknown index="20" dependencies="17 29" dependenciesKind="dependent dependent"/>
      <Unknown index="21" dependencies="16 23" dependenciesKind="dependent dependent"/>
      <Unknown index="24" dependencies="26" dependenciesKind="dependent"/>
      <Unknown index="25" dependencies="27" dependenciesKind="dependent"/>
      <Unknown index="39" dependencies="60" dependenciesKind="dependent"/>
      <Unknown index="43" dependencies="16 53" dependenciesKind="dependent dependent"/>
      <Unknown index="44" dependencies="17 41 54" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="45" dependencies="16 47" dependenciesKind="dependent dependent"/>
      <Unknown index="46" dependencies="17 42 48" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="49" dependencies="51" dependenciesKind="dependent"/>
      <Unknown index="50" dependencies="52" dependenciesKind="dependent"/>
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
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
