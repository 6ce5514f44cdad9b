key: [unclosed
  - : :
