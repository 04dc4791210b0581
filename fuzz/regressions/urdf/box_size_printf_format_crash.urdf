<?0"?>
<!-- Toths).-->
<robot name="arm">
  <link name="base"><visual><geometry><mesh filename="esh.s3 2"/></geometry></visual>
    <collision><geometry><box size="ÿÿð¯¯ð¯¯ð¯¯òòòòÚòò¯¯ð¯¯ð¯¯ÿòòòò<ð¯¯ð¯¯ðÿÿÿÿÿÿÿòòòòòð¯¯ð¯¯ð¯¯òòòòòòòòòòòòòòð¯¯ð¯¯ð¯¯ÿòòòò<ð¯¯l%ngth=ð¯¯ðÿÿÿÿÿÿÿ"/></geometry></collision></link>
  <link name="tiS"></link> joint>
</robot>
