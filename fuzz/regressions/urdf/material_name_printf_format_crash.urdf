<robot name="r"><material name="%n%n%n%n%n%n%n%n%n%n"/><link name="a"/></robot>
