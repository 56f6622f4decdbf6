<?xml version="1.0"?>
<!-- a robot without links -->
<robot name="bad">

</robot>
