<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wickens-two-axle" guid="{96b725cf-441b-a920-af92-dce5272a7376}" description="Two-axle vehicle: one car body on two wheelsets with primary lateral, yaw and roll springs" author="railfmu" version="0.1.0" license="Apache-2.0" generationTool="railfmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="cphi" valueReference="11" causality="parameter" variability="fixed" description="roll damping per wheelset cφ (chosen)">
      <Real unit="N.m.s/rad" min="0.0" max="100000000000.0" start="20000.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="cpsi" valueReference="12" causality="parameter" variability="fixed" description="yaw damping per wheelset cψ">
      <Real unit="N.m.s/rad" min="0.0" max="100000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="cy" valueReference="13" causality="parameter" variability="fixed" description="lateral damping per wheelset cy (chosen)">
      <Real unit="N.s/m" min="0.0" max="100000000000.0" start="15000.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="d" valueReference="14" causality="parameter" variability="fixed" description="height of the primary suspension below the body&apos;s centre of mass d (chosen)">
      <Real unit="m" start="0.8"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="delta0" valueReference="15" causality="parameter" variability="fixed" description="contact angle at central position δ0 (Fig 2.2 profile)">
      <Real unit="rad" min="-1.5" max="1.5" start="0.0493"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="epsilon" valueReference="16" causality="parameter" variability="fixed" description="contact angle parameter ε (Fig 2.2 profile)">
      <Real unit="1" min="-1000.0" max="1000.0" start="6.423"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="f11" valueReference="17" causality="parameter" variability="fixed" description="longitudinal creep coefficient f11 (Table 7.1)">
      <Real unit="N" min="0.0" max="100000000000.0" start="8830000.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="f22" valueReference="18" causality="parameter" variability="fixed" description="lateral creep coefficient f22 (Table 7.1)">
      <Real unit="N" min="0.0" max="100000000000.0" start="8060000.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="f23" valueReference="19" causality="parameter" variability="fixed" description="lateral/spin creep coefficient f23 (Table 7.1)">
      <Real unit="N.m" min="-100000000000.0" max="100000000000.0" start="17700.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="f33" valueReference="20" causality="parameter" variability="fixed" description="spin creep coefficient f33 (not printed in the book; chosen; unused by the linear model)">
      <Real unit="N.m2" min="0.0" max="100000000000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="h" valueReference="21" causality="parameter" variability="fixed" description="semi-wheelbase h (chosen)">
      <Real unit="m" min="-1000.0" max="1000.0" start="4.5"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="kphi" valueReference="22" causality="parameter" variability="fixed" description="roll stiffness per wheelset kφ (chosen)">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="1000000.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="kpsi" valueReference="23" causality="parameter" variability="fixed" description="yaw stiffness per wheelset kψ = 2 kx b² (chosen: kx = 1.25 MN/m, b = 1 m)">
      <Real unit="N.m/rad" min="0.0" max="1000000000000000.0" start="2500000.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="ky" valueReference="24" causality="parameter" variability="fixed" description="lateral stiffness per wheelset ky (chosen)">
      <Real unit="N/m" min="0.0" max="1000000000000000.0" start="400000.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="l" valueReference="25" causality="parameter" variability="fixed" description="half the distance between contact points l">
      <Real unit="m" min="0.001" max="10.0" start="0.7452"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="lambda" valueReference="26" causality="parameter" variability="fixed" description="conicity λ (the value fitted to Table 7.2)">
      <Real unit="1" min="-1000.0" max="1000.0" start="0.1143"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="m" valueReference="27" causality="parameter" variability="fixed" description="wheelset mass m (Table 7.1)">
      <Real unit="kg" min="0.001" max="10000000.0" start="1250.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="mb" valueReference="28" causality="parameter" variability="fixed" description="car body mass mb (chosen)">
      <Real unit="kg" min="0.001" max="10000000.0" start="18000.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="r0" valueReference="29" causality="parameter" variability="fixed" description="nominal rolling radius r0">
      <Real unit="m" min="0.001" max="10.0" start="0.45"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="wheelset[1].y_start" valueReference="30" causality="parameter" variability="fixed" description="initial value of wheelset[1].y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="wheelset[1].psi_start" valueReference="31" causality="parameter" variability="fixed" description="initial value of wheelset[1].psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="wheelset[2].y_start" valueReference="32" causality="parameter" variability="fixed" description="initial value of wheelset[2].y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="wheelset[2].psi_start" valueReference="33" causality="parameter" variability="fixed" description="initial value of wheelset[2].psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="body.y_start" valueReference="34" causality="parameter" variability="fixed" description="initial value of body.y">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="body.phi_start" valueReference="35" causality="parameter" variability="fixed" description="initial value of body.phi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="body.psi_start" valueReference="36" causality="parameter" variability="fixed" description="initial value of body.psi">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="wheelset[1].y_rate_start" valueReference="37" causality="parameter" variability="fixed" description="initial rate of change of wheelset[1].y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="wheelset[1].psi_rate_start" valueReference="38" causality="parameter" variability="fixed" description="initial rate of change of wheelset[1].psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="wheelset[2].y_rate_start" valueReference="39" causality="parameter" variability="fixed" description="initial rate of change of wheelset[2].y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="wheelset[2].psi_rate_start" valueReference="40" causality="parameter" variability="fixed" description="initial rate of change of wheelset[2].psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="body.y_rate_start" valueReference="41" causality="parameter" variability="fixed" description="initial rate of change of body.y">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="body.phi_rate_start" valueReference="42" causality="parameter" variability="fixed" description="initial rate of change of body.phi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="body.psi_rate_start" valueReference="43" causality="parameter" variability="fixed" description="initial rate of change of body.psi">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="wheelset[1].y" valueReference="44" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="wheelset[1].psi" valueReference="45" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="wheelset[2].y" valueReference="46" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="wheelset[2].psi" valueReference="47" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="body.y" valueReference="48" causality="output" variability="continuous" description="lateral displacement from the track centreline">
      <Real unit="m" displayUnit="mm" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="body.phi" valueReference="49" causality="output" variability="continuous" description="roll angle">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="body.psi" valueReference="50" causality="output" variability="continuous" description="yaw angle from the local track tangent">
      <Real unit="rad" displayUnit="mrad" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="wheelset[1].y_rate" valueReference="51" causality="output" variability="continuous" description="rate of change of wheelset[1].y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="wheelset[1].psi_rate" valueReference="52" causality="output" variability="continuous" description="rate of change of wheelset[1].psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="wheelset[2].y_rate" valueReference="53" causality="output" variability="continuous" description="rate of change of wheelset[2].y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="wheelset[2].psi_rate" valueReference="54" causality="output" variability="continuous" description="rate of change of wheelset[2].psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="body.y_rate" valueReference="55" causality="output" variability="continuous" description="rate of change of body.y">
      <Real unit="m/s" displayUnit="km/h" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="body.phi_rate" valueReference="56" causality="output" variability="continuous" description="rate of change of body.phi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="body.psi_rate" valueReference="57" causality="output" variability="continuous" description="rate of change of body.psi">
      <Real unit="rad/s" displayUnit="mrad/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="wheelset[1].ay" valueReference="58" causality="output" variability="continuous" description="lateral acceleration of wheelset[1].y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="wheelset[2].ay" valueReference="59" causality="output" variability="continuous" description="lateral acceleration of wheelset[2].y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="body.ay" valueReference="60" causality="output" variability="continuous" description="lateral acceleration of body.y in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant under the vehicle&apos;s centre, g = 9.81 m/s2)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="wheelset[1].left.Fx" valueReference="61" causality="output" variability="continuous" description="longitudinal creep force on the left wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="wheelset[1].left.Fy" valueReference="62" causality="output" variability="continuous" description="lateral creep force on the left wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="wheelset[1].right.Fx" valueReference="63" causality="output" variability="continuous" description="longitudinal creep force on the right wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="wheelset[1].right.Fy" valueReference="64" causality="output" variability="continuous" description="lateral creep force on the right wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="wheelset[2].left.Fx" valueReference="65" causality="output" variability="continuous" description="longitudinal creep force on the left wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="wheelset[2].left.Fy" valueReference="66" causality="output" variability="continuous" description="lateral creep force on the left wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="wheelset[2].right.Fx" valueReference="67" causality="output" variability="continuous" description="longitudinal creep force on the right wheel (linear Kalker, −f11·ξx), positive towards the vehicle&apos;s front; 0 with independently rotating wheels">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="wheelset[2].right.Fy" valueReference="68" causality="output" variability="continuous" description="lateral creep force on the right wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force&apos;s lateral component">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="stability.margin" valueReference="69" causality="output" variability="continuous" description="real part of the least-damped eigenvalue of the linear vehicle at the current speed (&gt; 0: unstable)">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="stability.frequency" valueReference="70" causality="output" variability="continuous" description="frequency of the least-damped eigenvalue at the current speed">
      <Real unit="Hz"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="68" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 2 3" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="70" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="71" dependencies="1" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="11" dependencies="28 29" dependenciesKind="dependent dependent"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
