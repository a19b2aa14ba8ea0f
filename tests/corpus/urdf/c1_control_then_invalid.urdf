<robot name="aÂ“À"/>
