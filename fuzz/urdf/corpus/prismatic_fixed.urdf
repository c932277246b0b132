<robot name="p"><link name="w"/><link name="s"><visual><origin xyz="0 0 0" rpy="0 1.57 0"/><geometry><cylinder radius="0.01" length="0.2"/></geometry></visual></link><link name="t"><visual><geometry><box size="0.01 0.02 0.03"/></geometry></visual></link>
<joint name="slide" type="prismatic"><parent link="w"/><child link="s"/><axis xyz="1 0 0"/><limit lower="-0.1" upper="0.1" velocity="2" effort="10"/></joint>
<joint name="tool" type="fixed"><parent link="s"/><child link="t"/><origin xyz="0.05 0 0"/></joint></robot>
