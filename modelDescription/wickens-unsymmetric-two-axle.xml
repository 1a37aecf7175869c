<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wickens-unsymmetric-two-axle" guid="{4b2182e1-4c09-d6e9-6510-a97f48ca4dbd}" description="Unsymmetric two-axle vehicle: unequal conicities, unequal front and rear primary suspension, body centre of mass ahead of the wheelbase centre" author="railfmu" version="0.1.0" license="Apache-2.0" generationTool="railfmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="I" valueReference="6" causality="parameter" variability="fixed" description="wheelset yaw inertia I (Table 7.1)">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="700.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="Ixb" valueReference="7" causality="parameter" variability="fixed" description="car body roll inertia Ixb (chosen)">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="25000.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="Iy" valueReference="8" causality="parameter" variability="fixed" description="wheelset spin inertia Iy (Table 7.1)">
      <Real unit="kg.m2" min="0.0" max="10000000000.0" start="250.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="Izb" valueReference="9" causality="parameter" variability="fixed" description="car body yaw inertia Izb (chosen: about mb L²/12 for a 15 m body)">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="350000.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="W" valueReference="10" causality="calculatedParameter" variability="fixed" initial="calculated" description="axle load W = (mb + 2m) g / 2; calculated: (mb + 2*m)*9.81/2 (follows the parameters it names; cannot be set)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="cb" valueReference="11" causality="parameter" variability="fixed" description="position of the body&apos;s centre of mass ahead of the mid-point of the wheelbase (chosen)">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="cphi" valueReference="12" causality="parameter" variability="fixed" description="roll damping per wheelset cφ (chosen)">
      <Real unit="N.m.s/rad" min="0.0" max="100000000000.0" start="20000.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="cpsi" valueReference="13" causality="parameter" variability="fixed" description="yaw damping per wheelset cψ">
      <Real unit="N.m.s/rad" min="0.0" max="100000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="cy" valueReference="14" causality="parameter" variability="fixed" description="lateral damping per wheelset cy (chosen)">
      <Real unit="N.s/m" min="0.0" max="100000000000.0" start="25000.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="d" valueReference="15" causality="parameter" variability="fixed" description="height of the primary suspension below the body&apos;s centre of mass d (chosen)">
      <Real unit="m" start="0.8"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="delta01" valueReference="16" causality="parameter" variability="fixed" description="central contact angle of the leading wheelset δ0 (Fig 2.2 profile)">
      <Real unit="rad" min="-1.5" max="1.5" start="0.0493"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="delta02" valueReference="17" causality="calculatedParameter" variability="fixed" initial="calculated" description="central contact angle of the trailing wheelset δ0 = λ2 (cone); calculated: lambda2 (follows the parameters it names; cannot be set)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="epsilon1" valueReference="18" causality="parameter" variability="fixed" description="contact angle parameter of the leading wheelset ε (Fig 2.2 profile)">
      <Real unit="1" min="-1000.0" max="1000.0" start="6.423"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="epsilon2" valueReference="19" causality="calculatedParameter" variability="fixed" initial="calculated" description="contact angle parameter of the trailing wheelset ε = λ/(1 − r0λ/l) (cone, eq 2.3.26); calculated: lambda2/(1 - r0*lambda2/l) (follows the parameters it names; cannot be set)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="f11" valueReference="20" causality="parameter" variability="fixed" description="longitudinal creep coefficient f11 (Table 7.1)">
      <Real unit="N" min="0.0" max="100000000000.0" start="8830000.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="f22" valueReference="21" causality="parameter" variability="fixed" description="lateral creep coefficient f22 (Table 7.1)">
      <Real unit="N" min="0.0" max="100000000000.0" start="8060000.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="f23" valueReference="22" causality="parameter" variability="fixed" description="lateral/spin creep coefficient f23 (Table 7.1)">
      <Real unit="N.m" min="-100000000000.0" max="100000000000.0" start="17700.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="f33" valueReference="23" causality="parameter" variability="fixed" description="spin creep coefficient f33 (not printed in the book; chosen; unused by the linear model)">
      <Real unit="N.m2" min="0.0" max="100000000000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="h" valueReference="24" causality="parameter" variability="fixed" description="semi-wheelbase h (chosen)">
      <Real unit="m" min="-1000.0" max="1000.0" start="4.5"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="kphi" valueReference="25" causality="parameter" variability="fixed" description="roll stiffness per wheelset kφ (chosen)">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="1000000.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="kpsi1" valueReference="26" causality="parameter" variability="fixed" description="yaw stiffness, leading wheelset kψ1 (chosen)">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="4000000.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="kpsi2" valueReference="27" causality="parameter" variability="fixed" description="yaw stiffness, trailing wheelset kψ2 (chosen)">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="1500000.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="ky1" valueReference="28" causality="parameter" variability="fixed" description="lateral stiffness, leading wheelset ky1 (chosen)">
      <Real unit="N/m" min="0.0" max="1000000000000000.0" start="600000.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="ky2" valueReference="29" causality="parameter" variability="fixed" description="lateral stiffness, trailing wheelset ky2 (chosen)">
      <Real unit="N/m" min="0.0" max="1000000000000000.0" start="300000.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="l" valueReference="30" causality="parameter" variability="fixed" description="half the distance between contact points l">
      <Real unit="m" min="0.001" max="10.0" start="0.7452"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="lambda1" valueReference="31" causality="parameter" variability="fixed" description="conicity of the leading wheelset λ1 (Fig 2.2 worn profile, λ of Table 7.2)">
      <Real unit="1" min="-1000.0" max="1000.0" start="0.1143"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="lambda2" valueReference="32" causality="parameter" variability="fixed" description="conicity of the trailing wheelset λ2 (new 1:20 cone)">
      <Real unit="1" min="-1000.0" max="1000.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="m" valueReference="33" causality="parameter" variability="fixed" description="wheelset mass m (Table 7.1)">
      <Real unit="kg" min="0.001" max="10000000.0" start="1250.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="mb" valueReference="34" causality="parameter" variability="fixed" description="car body mass mb (chosen)">
      <Real unit="kg" min="0.001" max="10000000.0" start="18000.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="r0" valueReference="35" causality="parameter" variability="fixed" description="nominal rolling radius r0">
      <Real unit="m" min="0.001" max="10.0" start="0.45"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="wheelset[1].y_start" valueReference="36" causality="parameter" variability="fixed" description="initial value of wheelset[1].y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="wheelset[1].psi_start" valueReference="37" causality="parameter" variability="fixed" description="initial value of wheelset[1].psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="wheelset[2].y_start" valueReference="38" causality="parameter" variability="fixed" description="initial value of wheelset[2].y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="wheelset[2].psi_start" valueReference="39" causality="parameter" variability="fixed" description="initial value of wheelset[2].psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="body.y_start" valueReference="40" causality="parameter" variability="fixed" description="initial value of body.y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="body.phi_start" valueReference="41" causality="parameter" variability="fixed" description="initial value of body.phi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="body.psi_start" valueReference="42" causality="parameter" variability="fixed" description="initial value of body.psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="wheelset[1].y_rate_start" valueReference="43" causality="parameter" variability="fixed" description="initial rate of change of wheelset[1].y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="wheelset[1].psi_rate_start" valueReference="44" causality="parameter" variability="fixed" description="initial rate of change of wheelset[1].psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="wheelset[2].y_rate_start" valueReference="45" causality="parameter" variability="fixed" description="initial rate of change of wheelset[2].y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="wheelset[2].psi_rate_start" valueReference="46" causality="parameter" variability="fixed" description="initial rate of change of wheelset[2].psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="body.y_rate_start" valueReference="47" causality="parameter" variability="fixed" description="initial rate of change of body.y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="body.phi_rate_start" valueReference="48" causality="parameter" variability="fixed" description="initial rate of change of body.phi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="body.psi_rate_start" valueReference="49" causality="parameter" variability="fixed" description="initial rate of change of body.psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="wheelset[1].y" valueReference="50" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="wheelset[1].psi" valueReference="51" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="wheelset[2].y" valueReference="52" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="wheelset[2].psi" valueReference="53" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="body.y" valueReference="54" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="body.phi" valueReference="55" causality="output" variability="continuous" description="roll angle">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="body.psi" valueReference="56" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="wheelset[1].y_rate" valueReference="57" causality="output" variability="continuous" description="rate of change of wheelset[1].y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="wheelset[1].psi_rate" valueReference="58" causality="output" variability="continuous" description="rate of change of wheelset[1].psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="wheelset[2].y_rate" valueReference="59" causality="output" variability="continuous" description="rate of change of wheelset[2].y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="wheelset[2].psi_rate" valueReference="60" causality="output" variability="continuous" description="rate of change of wheelset[2].psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="body.y_rate" valueReference="61" causality="output" variability="continuous" description="rate of change of body.y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="body.phi_rate" valueReference="62" causality="output" variability="continuous" description="rate of change of body.phi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="body.psi_rate" valueReference="63" causality="output" variability="continuous" description="rate of change of body.psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="wheelset[1].ay" valueReference="64" causality="output" variability="continuous" description="lateral acceleration of wheelset[1].y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="wheelset[2].ay" valueReference="65" causality="output" variability="continuous" description="lateral acceleration of wheelset[2].y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="body.ay" valueReference="66" causality="output" variability="continuous" description="lateral acceleration of body.y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="wheelset[1].left.Fx" valueReference="67" causality="output" variability="continuous" description="longitudinal creep force on the left wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="wheelset[1].left.Fy" valueReference="68" causality="output" variability="continuous" description="lateral creep force on the left wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="wheelset[1].right.Fx" valueReference="69" causality="output" variability="continuous" description="longitudinal creep force on the right wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="wheelset[1].right.Fy" valueReference="70" causality="output" variability="continuous" description="lateral creep force on the right wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="wheelset[2].left.Fx" valueReference="71" causality="output" variability="continuous" description="longitudinal creep force on the left wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="wheelset[2].left.Fy" valueReference="72" causality="output" variability="continuous" description="lateral creep force on the left wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="wheelset[2].right.Fx" valueReference="73" causality="output" variability="continuous" description="longitudinal creep force on the right wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="wheelset[2].right.Fy" valueReference="74" causality="output" variability="continuous" description="lateral creep force on the right wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="stability.margin" valueReference="75" causality="output" variability="continuous" description="real part of the least-damped eigenvalue of the linear vehicle at the current speed (&gt; 0: unstable)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="stability.frequency" valueReference="76" causality="output" variability="continuous" description="frequency of the least-damped eigenvalue at the current speed">
      <Real unit="Hz"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="68" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="70" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="71" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="72" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="73" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="74" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="75" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="76" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="77" dependencies="1" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="11" dependencies="34 35" dependenciesKind="dependent dependent"/>
      <Unknown index="18" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="20" dependencies="31 33 36" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
