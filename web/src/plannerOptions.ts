// The planner section of the sidebar: the deployer (listed by the server), local search and
// strict Stage One, the pruning rule; they make a job's options.

import { deployers as fetchDeployers, type Deployer, type PlanOptions } from './api';
import type { FieldErrors } from './errors';
import { PRUNE_RULES, type PruneRule } from './generated/contract';
import { $ } from './ui';

export class PlannerOptions {
  private list: Deployer[] = [];
  private deployer = '';
  private strict = false;
  private localSearch = true;
  private prune: PruneRule = PRUNE_RULES[0];

  constructor(private errors: FieldErrors) {
    const host = $('form-planner');
    host.innerHTML = `
      <div class="form">
        <div class="field wide" data-pointer="/options/deployer">
          <label for="deployer-select">deployer</label>
          <select id="deployer-select" data-testid="deployer-select"></select>
        </div>
        <div class="deployer-note" id="deployer-note"></div>
        <div class="field check"><label for="opt-local-search">local search (relocate, exchange, 2-opt*)</label><input type="checkbox" id="opt-local-search" checked></div>
        <div class="field check"><label for="opt-strict">strict Stage One (all or nothing)</label><input type="checkbox" id="opt-strict"></div>
        <div class="field wide" data-pointer="/options/prune" title="end_to_end: drop a station when every joined station keeps its backhaul and every point with C2 keeps it; paper: Algorithm 3 literally (C_conn = 1)">
          <label for="prune-select">pruning</label>
          <select id="prune-select" data-testid="prune-select"></select>
        </div>
      </div>`;
    const sel = $<HTMLSelectElement>('deployer-select');
    errors.register('/options/deployer', sel.parentElement!, [sel]);
    errors.register('/options', host, []);
    sel.addEventListener('change', () => {
      this.deployer = sel.value;
      this.describe();
      this.errors.set('server', []);
    });
    $<HTMLInputElement>('opt-local-search').addEventListener('change', (e) => (this.localSearch = (e.target as HTMLInputElement).checked));
    const prune = $<HTMLSelectElement>('prune-select');
    for (const r of PRUNE_RULES) prune.add(new Option(r + (r === PRUNE_RULES[0] ? ' (default)' : ''), r));
    prune.value = this.prune;
    errors.register('/options/prune', prune.parentElement!, [prune]);
    prune.addEventListener('change', () => (this.prune = prune.value as PruneRule));
    $<HTMLInputElement>('opt-strict').addEventListener('change', (e) => (this.strict = (e.target as HTMLInputElement).checked));
  }

  /** Lists the server's deployers (the built-in default alone if the server does not answer). */
  async load(): Promise<void> {
    try {
      this.list = await fetchDeployers();
    } catch (e) {
      this.list = [{ name: 'mincover', kind: 'builtin', default: true, uses_all_stations: false }];
      console.warn('deployers:', e);
    }
    const sel = $<HTMLSelectElement>('deployer-select');
    sel.replaceChildren();
    for (const d of this.list) sel.add(new Option(d.name + (d.default ? ' (default)' : ''), d.name));
    this.deployer = (this.list.find((d) => d.default) ?? this.list[0])?.name ?? '';
    sel.value = this.deployer;
    this.describe();
  }

  options(): PlanOptions {
    return { deployer: this.deployer || undefined, strict: this.strict, local_search: this.localSearch, prune: this.prune };
  }

  private describe(): void {
    const d = this.list.find((x) => x.name === this.deployer);
    $('deployer-note').textContent = d
      ? `${d.summary ? `${d.summary}. ` : ''}(${d.kind}${d.default ? ', default' : ''}${d.uses_all_stations ? '; places all max UAV-BSs' : '; places up to max UAV-BSs'})`
      : '';
  }
}
