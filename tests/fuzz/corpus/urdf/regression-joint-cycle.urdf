<robot name="r"><link name="base"/><link name="tip"/>
<joint name="j1" type="fixed"><parent link="base"/><child link="tip"/></joint>
<joint name="j2" type="fixed"><parent link="tip"/><child link="base"/></joint>
</robot>
