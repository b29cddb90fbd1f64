import js from '@eslint/js';
import globals from 'globals';
import prettier from 'eslint-config-prettier';
import { builtinModules } from 'node:module';

/** Node built-ins that shared/ must not import: it runs unchanged in the browser. */
const nodeBuiltins = ['node:*', ...builtinModules];

export default [
  {
    ignores: ['node_modules/', 'test-results/', 'playwright-report/', 'coverage/', 'docs/bench/'],
  },
  js.configs.recommended,
  prettier,
  {
    languageOptions: { ecmaVersion: 2024, sourceType: 'module' },
    rules: {
      'no-unused-vars': ['error', { argsIgnorePattern: '^_', caughtErrorsIgnorePattern: '^_' }],
      eqeqeq: ['error', 'always'],
      'prefer-const': 'error',
    },
  },
  {
    files: ['server/**', 'tools/**', 'bench/**', 'tests/**', '*.config.js'],
    languageOptions: { globals: { ...globals.node } },
  },
  {
    // Jest's globals: its suites, and the contract suites they share (tests/helpers/*-contract.js).
    files: ['tests/unit/**', 'tests/integration/**', 'tests/gpu/**', 'tests/helpers/*-contract.js'],
    languageOptions: { globals: { ...globals.jest } },
  },
  {
    files: ['client/**'],
    languageOptions: { globals: { ...globals.browser } },
  },
  {
    files: ['tests/e2e/**'],
    languageOptions: { globals: { ...globals.node, ...globals.browser } },
  },
  {
    // shared/ runs in Node and in the browser: no globals of either, no Node
    // built-ins, and nothing from server/ or client/ (docs/architecture.md).
    files: ['shared/**'],
    languageOptions: { globals: { ...globals['shared-node-browser'] } },
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            { group: nodeBuiltins, message: 'shared/ must run in the browser: no Node built-ins.' },
            {
              group: ['**/server/**', '**/client/**'],
              message: 'shared/ imports nothing from server/ or client/.',
            },
          ],
        },
      ],
    },
  },
  {
    // Determinism (docs/physics.md): only + - * / and Math.sqrt/abs/min/max/floor,
    // which IEEE-754 makes bit-exact in every engine. Trig, pow and ** are not. The hole
    // analysis is held to it too (the same file, the same analysis everywhere), but for its
    // drawing (heatmap.js), which is not part of the analysis.
    files: ['shared/physics/**', 'shared/analysis/**'],
    ignores: ['shared/analysis/heatmap.js'],
    rules: {
      'no-restricted-properties': [
        'error',
        ...[
          'sin',
          'cos',
          'tan',
          'asin',
          'acos',
          'atan',
          'atan2',
          'pow',
          'hypot',
          'exp',
          'log',
          'cbrt',
          'random',
        ].map((property) => ({
          object: 'Math',
          property,
          message:
            'Not bit-exact across JS engines; shared/physics and shared/analysis must stay deterministic.',
        })),
      ],
      'no-restricted-syntax': [
        'error',
        {
          selector: "BinaryExpression[operator='**']",
          message: '** is not bit-exact across engines.',
        },
        {
          selector: "AssignmentExpression[operator='**=']",
          message: '** is not bit-exact across engines.',
        },
      ],
    },
  },
];
