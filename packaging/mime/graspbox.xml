<?xml version="1.0" encoding="UTF-8"?>
<!-- File types of Graspbox for shared-mime-info, installed to share/mime/packages/.
     Every Graspbox YAML file names its kind in a top-level key (docs/builtin-model.md,
     docs/hand-file.md): graspbox_scene, graspbox_object, graspbox_hand. The globs name the usual
     files (a glob match wins over magic, so a renamed x.yaml is plain YAML); the magic types files
     whose name says nothing. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-graspbox-scene">
    <comment>Graspbox scene</comment>
    <sub-class-of type="application/x-yaml"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.scene.yaml"/>
    <magic priority="60">
      <match type="string" value="graspbox_scene:" offset="0:1024"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-graspbox-object">
    <comment>Graspbox object</comment>
    <sub-class-of type="application/x-yaml"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.object.yaml"/>
    <magic priority="60">
      <match type="string" value="graspbox_object:" offset="0:1024"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-graspbox-hand">
    <comment>Graspbox hand description</comment>
    <sub-class-of type="application/x-yaml"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="hand.yaml"/>
    <glob pattern="*.hand.yaml"/>
    <magic priority="60">
      <match type="string" value="graspbox_hand:" offset="0:1024"/>
    </magic>
  </mime-type>
  <mime-type type="model/x-urdf">
    <comment>URDF robot description</comment>
    <acronym>URDF</acronym>
    <expanded-acronym>Unified Robot Description Format</expanded-acronym>
    <sub-class-of type="application/xml"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.urdf"/>
    <root-XML namespaceURI="" localName="robot"/>
  </mime-type>
</mime-info>
