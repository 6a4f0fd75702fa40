<!-- A ball on a vertical slide "z" [m] (+up), 1 kg, under gravity, with a motor on it: the exercise
     plug-in exercise_drop's model, found beside its library (never in the working directory). -->
<mujoco model="drop">
  <option timestep="0.001" integrator="RK4" gravity="0 0 -9.81"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
  </visual>
  <default>
    <geom contype="0" conaffinity="0"/>
  </default>
  <worldbody>
    <light pos="0 -2 3" dir="0 0.5 -1" directional="true"/>
    <geom name="floor" type="plane" pos="0 0 -1" size="2 2 0.1" rgba="0.8 0.8 0.8 1"/>
    <body name="ball" pos="0 0 1">
      <joint name="z" type="slide" axis="0 0 1"/>
      <geom name="ball" type="sphere" size="0.08" mass="1" rgba="0.8 0.3 0.2 1"/>
      <site name="ball" size="0.01"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="f" joint="z"/>
  </actuator>
</mujoco>
