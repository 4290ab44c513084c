title: bom only
