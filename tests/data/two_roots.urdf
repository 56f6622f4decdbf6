<?xml version="1.0"?>
<!-- two links, no joint: two roots -->
<robot name="bad">
<link name="base"/>
<link name="other"/>
</robot>
