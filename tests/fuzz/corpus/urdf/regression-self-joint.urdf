<robot name="r"><link name="base"/><link name="tip"/>
<joint name="j" type="fixed"><parent link="tip"/><child link="tip"/></joint>
</robot>
