<robot name="c">
  <link name="base"><visual><geometry><box size="1 1 1"/></geometry></visual></link>
  <link name="a"/><link name="tip"/>
  <joint name="waist" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint>
  <joint name="flange" type="fixed"><parent link="a"/><child link="tip"/><origin xyz="0 0 0.05"/></joint>
</robot>
