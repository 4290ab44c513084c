title: [unclosed
