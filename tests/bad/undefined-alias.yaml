title: anchors
masses: *nowhere
